// Malformed and random packets on every port must never crash the firmware, break its
// invariants, or change what they must not (read-only params).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"
#include "tests/firmware/toy_quad.h"

namespace crazysim::fw {
namespace {

using testing::Pack;

// Valid packets of every service, to be mutated.
std::vector<CrtpPacket> seeds() {
  std::vector<CrtpPacket> s;
  s.push_back(Pack().u8(3).to(CrtpPort::Param, 0));
  s.push_back(Pack().u8(2).u16(5).to(CrtpPort::Param, 0));
  s.push_back(Pack().u16(5).to(CrtpPort::Param, 1));
  s.push_back(Pack().u16(5).f(1.0f).to(CrtpPort::Param, 2));
  s.push_back(Pack().u8(0).str("posCtlPid").str("thrustBase").u8(9).u16(1).to(CrtpPort::Param, 3));
  s.push_back(Pack().u8(8).u16(3).to(CrtpPort::Param, 3));
  s.push_back(Pack().u8(3).to(CrtpPort::Log, 0));
  s.push_back(Pack().u8(6).u8(1).u8(7).u16(3).u8(2).u16(40).to(CrtpPort::Log, 1));
  s.push_back(Pack().u8(3).u8(1).u8(1).to(CrtpPort::Log, 1));
  s.push_back(Pack().u8(8).u8(1).u16(1).to(CrtpPort::Log, 1));
  s.push_back(Pack().u8(2).u8(0).to(CrtpPort::Mem, 0));
  s.push_back(Pack().u8(0).u32(10).u8(20).to(CrtpPort::Mem, 1));
  s.push_back(Pack().u8(0).u32(10).u8(1).u8(2).u8(3).to(CrtpPort::Mem, 2));
  s.push_back(Pack().f(1).f(2).f(3).to(CrtpPort::Localization, 0));
  s.push_back(Pack().u8(8).f(1).f(2).f(3).f(0).f(0).f(0).f(1).to(CrtpPort::Localization, 1));
  s.push_back(
      Pack().u8(9).u8(0).i16(1).i16(2).i16(3).u32(0xC0000000u).to(CrtpPort::Localization, 1));
  s.push_back(Pack().u8(0).i16(1).i16(2).i16(3).to(CrtpPort::Localization, 2));
  s.push_back(Pack().u8(7).f(0).f(0).f(1).f(0).to(CrtpPort::GenericSetpoint, 0));
  s.push_back(Pack()
                  .u8(6)
                  .i16(1)
                  .i16(1)
                  .i16(1)
                  .i16(0)
                  .i16(0)
                  .i16(0)
                  .i16(0)
                  .i16(0)
                  .i16(0)
                  .u32(0)
                  .i16(0)
                  .i16(0)
                  .i16(0)
                  .to(CrtpPort::GenericSetpoint, 0));
  s.push_back(Pack().u8(3).u8(2).u16(1500).u16(1500).u16(1500).u16(1200).u16(1000).u16(1000).to(
      CrtpPort::GenericSetpoint, 0));
  s.push_back(Pack().u8(0).u32(100).to(CrtpPort::GenericSetpoint, 1));
  s.push_back(Pack().f(0).f(0).f(0).u16(0).to(CrtpPort::Setpoint, 0));
  s.push_back(testing::takeoff_or_land(7, 1.0f, 2.0f));
  s.push_back(testing::go_to(0.5f, 0, 1, 2));
  s.push_back(
      Pack().u8(11).u8(0).u8(0).u8(0).f(1).f(1).f(1).f(0).f(2).to(CrtpPort::HighLevelCommander, 0));
  s.push_back(Pack().u8(6).u8(1).u8(1).u8(0).u32(0).u8(1).to(CrtpPort::HighLevelCommander, 0));
  s.push_back(Pack().u8(13).u8(0).u8(1).u8(1).u8(1).u8(1).f(1).to(CrtpPort::HighLevelCommander, 0));
  s.push_back(Pack().u8(0x0C).to(CrtpPort::Supervisor, 0));
  s.push_back(Pack().u8(1).u8(1).to(CrtpPort::Supervisor, 1));
  s.push_back(Pack().u8(0).to(CrtpPort::Platform, 1));
  s.push_back(Pack().u8(1).to(CrtpPort::Link, 1));
  // Issue 23's shapes: a create and appends of ops whose type names no log type (the
  // mutations then vary the types, ids and counts), and the app channel.
  s.push_back(Pack().u8(5).to(CrtpPort::Log, 1));
  s.push_back(Pack().u8(6).u8(1).to(CrtpPort::Log, 1));
  Pack zero_ops;
  zero_ops.u8(7).u8(1);
  for (int i = 0; i < 9; ++i) zero_ops.u8(0).u16(3);
  s.push_back(zero_ops.to(CrtpPort::Log, 1));
  s.push_back(Pack().u8(1).u8(2).u8(3).to(CrtpPort::Platform, 2));
  return s;
}

TEST(CrtpFuzz, RandomAndMutatedPacketsKeepTheFirmwareSane) {
  std::mt19937 rng(1234);  // fixed seed: the same packets every run
  const auto base = seeds();
  for (int round = 0; round < 8; ++round) {
    Crazyflie cf{PlatformConfig{}};
    testing::ToyQuad quad;
    const double ro_before = *cf.param("deck.bcFlow2");
    for (int i = 0; i < 10000; ++i) {
      CrtpPacket p;
      const int kind = static_cast<int>(rng() % 3);
      if (kind == 0) {  // fully random
        p.header = static_cast<std::uint8_t>(rng());
        p.size = static_cast<std::uint8_t>(rng() % 31);
        for (auto& b : p.data) b = static_cast<std::uint8_t>(rng());
      } else {  // a valid packet, mutated
        p = base[rng() % base.size()];
        if (rng() % 2) p.size = static_cast<std::uint8_t>(rng() % (p.size + 1));
        const int flips = static_cast<int>(rng() % 4);
        for (int k = 0; k < flips && p.size > 0; ++k) {
          p.data[rng() % p.size] = static_cast<std::uint8_t>(rng());
        }
        if (kind == 2 && p.size < 30)
          p.size = static_cast<std::uint8_t>(p.size + rng() % (31 - p.size));
      }
      cf.receive(p);
      if (i % 3 == 0) testing::fly(cf, quad, 1);
      for (const auto& out : cf.outbox()) ASSERT_LE(out.size, kCrtpMaxPayload);
      cf.outbox().clear();
    }
    // A packet claiming more than 30 bytes is dropped, not read past the buffer.
    CrtpPacket huge;
    huge.header = 0x2C;
    huge.size = 200;
    cf.receive(huge);
    EXPECT_EQ(*cf.param("deck.bcFlow2"), ro_before);
    EXPECT_LE(cf.stack().log_service.block_count(), LogService::kMaxBlocks);
    EXPECT_LE(cf.stack().log_service.op_count(), LogService::kMaxOps);
    // Still listening after all that: a localization emergency stop stops every motor.
    cf.receive(Pack()
                   .u8(LocalizationService::kEmergencyStop)
                   .to(CrtpPort::Localization, LocalizationService::kGeneric));
    // It waits its turn behind the fuzzed packets still queued: 50 ms is ample.
    testing::fly(cf, quad, 50);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(cf.motor_pwm()[k], 0) << "motor " << k + 1;
    const auto& st = cf.stack().state;
    EXPECT_TRUE(std::isfinite(st.position.z));
    // And still answering its clients: the log service resets, takes a block and sends it.
    auto r = testing::exchange(cf, Pack().u8(LogService::kReset).to(CrtpPort::Log, 1));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].data[2], 0);
    const auto vbat = static_cast<std::uint16_t>(cf.stack().registry.find_log("pm.vbat"));
    r = testing::exchange(cf, Pack().u8(6).u8(9).u8(7).u16(vbat).to(CrtpPort::Log, 1));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].data[2], 0);
    r = testing::exchange(cf, Pack().u8(3).to(CrtpPort::Param, 0));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].size, 7);
  }
}

}  // namespace
}  // namespace crazysim::fw
