// crtp.rxRate and crtp.txRate (crtp.c's link statistics) on a whole drone: packets per
// second in each direction, taken at a packet once 500 ms passed.
#include "firmware/crtp/crtp_stats.h"

#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::Pack;

CrtpPacket echo() { return Pack().u8(42).to(CrtpPort::Link, 0); }

// `ms` ticks; an echo request every `echo_period_ms` (0: none), answered by the link service.
void run(Crazyflie& cf, int ms, int echo_period_ms) {
  SensorInput in;
  for (int i = 0; i < ms; ++i) {
    if (echo_period_ms > 0 && cf.tick_count() % static_cast<std::uint32_t>(echo_period_ms) == 0)
      cf.receive(echo());
    cf.tick(in);
    cf.outbox().clear();  // what the runtime does after each tick: the packets left
  }
}

TEST(CrtpStats, CountsPacketsEachWay) {
  Crazyflie cf{PlatformConfig{}};
  EXPECT_EQ(*cf.log_value("crtp.rxRate"), 0.0);
  EXPECT_EQ(*cf.log_value("crtp.txRate"), 0.0);
  run(cf, 2000, 5);  // 200 echo requests a second, each answered once
  EXPECT_NEAR(*cf.log_value("crtp.rxRate"), 200.0, 2.0);
  EXPECT_NEAR(*cf.log_value("crtp.txRate"), 200.0, 2.0);

  // A log block every 10 ms adds 100 packets a second downlink, none uplink.
  const auto id = static_cast<std::uint16_t>(cf.stack().registry.find_log("pm.vbat"));
  cf.receive(Pack().u8(6).u8(1).u8(7).u16(id).to(CrtpPort::Log, 1));  // create block 1
  cf.receive(Pack().u8(8).u8(1).u16(10).to(CrtpPort::Log, 1));        // start, 10 ms
  run(cf, 2000, 5);
  EXPECT_NEAR(*cf.log_value("crtp.rxRate"), 200.0, 2.0);
  EXPECT_NEAR(*cf.log_value("crtp.txRate"), 300.0, 3.0);

  // The uplink stops: the rates are taken at the downlink's packets, so rx falls to 0.
  run(cf, 1000, 0);
  EXPECT_EQ(*cf.log_value("crtp.rxRate"), 0.0);
  EXPECT_NEAR(*cf.log_value("crtp.txRate"), 100.0, 2.0);

  // Everything stops: no packet takes new rates, so the last ones stay (as crtp.c).
  cf.receive(Pack().u8(5).to(CrtpPort::Log, 1));  // reset: every block deleted
  run(cf, 10, 0);
  const double tx = *cf.log_value("crtp.txRate");
  run(cf, 2000, 0);
  EXPECT_EQ(*cf.log_value("crtp.txRate"), tx);
}

TEST(CrtpStats, NullPacketsCountAsReceived) {
  // cflib's radio driver polls with null packets: they reach the CRTP layer too.
  Crazyflie cf{PlatformConfig{}};
  CrtpPacket null_packet;
  null_packet.header = 0xFF;
  null_packet.size = 0;
  SensorInput in;
  for (int i = 0; i < 1200; ++i) {
    cf.receive(null_packet);
    cf.tick(in);
    cf.outbox().clear();
  }
  EXPECT_NEAR(*cf.log_value("crtp.rxRate"), 1000.0, 3.0);
  EXPECT_EQ(*cf.log_value("crtp.txRate"), 0.0);
}

// Every packet the drone queues is counted once: replies to packets, log blocks, and what an
// app sends (the tick itself sends only log blocks, counted as the log service sends them).
TEST(CrtpStats, EveryQueuedPacketIsCounted) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  Crazyflie cf{config};
  const auto id = static_cast<std::uint16_t>(cf.stack().registry.find_log("stateEstimate.z"));
  cf.receive(Pack().u8(6).u8(1).u8(7).u16(id).to(CrtpPort::Log, 1));
  cf.receive(Pack().u8(8).u8(1).u16(7).to(CrtpPort::Log, 1));
  cf.receive(Pack().u8(6).u8(2).u8(7).u16(id).to(CrtpPort::Log, 1));
  cf.receive(Pack().u8(8).u8(2).u16(20).to(CrtpPort::Log, 1));
  std::uint32_t queued = static_cast<std::uint32_t>(cf.outbox().size());
  std::uint32_t received = 4;
  cf.outbox().clear();
  SensorInput in;
  in.acc_g[2] = 1.0f;
  for (int i = 0; i < 3000; ++i) {
    if (i % 3 == 0) {
      cf.receive(echo());
      ++received;
    }
    if (i % 50 == 0) {
      cf.receive(Pack().u8(0).to(CrtpPort::Param, 0));  // param TOC info
      ++received;
    }
    cf.tick(in);
    queued += static_cast<std::uint32_t>(cf.outbox().size());
    cf.outbox().clear();
  }
  EXPECT_GT(queued, 1000u + 560u);
  EXPECT_EQ(cf.stack().crtp_stats.tx_count(), queued);
  EXPECT_EQ(cf.stack().crtp_stats.rx_count(), received);
}

// Found by fuzz_crtp_all: a hundred packets in the first millisecond are 101000 packets/s,
// past a u16 (the cast was undefined behaviour); the rate reads as the largest u16.
TEST(CrtpStats, ABurstPastWhatAU16HoldsReadsItsLargest) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  for (int i = 0; i < 100; ++i) cf.receive(Pack().u8(1).to(CrtpPort::Console, 0));
  cf.tick(in);
  cf.receive(Pack().u8(1).to(CrtpPort::Console, 0));
  EXPECT_EQ(*cf.log_value("crtp.rxRate"), 65535.0);
}

}  // namespace
}  // namespace crazysim::fw
