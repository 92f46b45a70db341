#include "runtime/serve/external_clients.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "runtime/client/udp_link.h"

namespace crazysim::rt {
namespace {

// Ticks the radio like the serve loop does until `done` or 1 s of wall time.
template <typename Done>
void run_ticks(ExternalClients& ext, Radio& radio, dsl::SimTime& now, Done done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (!done() && std::chrono::steady_clock::now() < end) {
    ext.inject(now, radio);
    radio.deliver_uplink(now, nullptr);
    radio.deliver_downlink(now, [&](int d, const fw::CrtpPacket& p) { ext.deliver(d, p); });
    now += 1000;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

TEST(ExternalClients, ScanPollIsAnsweredOverTheRadio) {
  UdpBridge bridge("127.0.0.1", 0, 2);
  const int base = bridge.port(0);
  dsl::RadioProfile p;
  p.downlink.a_s = 2e-3;  // the answer takes the downlink's latency
  Radio radio({p}, {0, 0}, 1);
  ExternalClients ext(bridge);
  client::UdpLink link("udp://127.0.0.1:" + std::to_string(base + 1));
  const std::uint8_t poll = 0xFF;
  link.send_raw(&poll, 1);
  dsl::SimTime now = 0;
  run_ticks(ext, radio, now, [&] { return ext.counters().downlink > 0; });
  fw::CrtpPacket in;
  ASSERT_TRUE(link.receive(in, 500));
  EXPECT_EQ(in.header, 0xF3);
  EXPECT_EQ(in.size, 0);
  EXPECT_EQ(ext.counters().polls, 1u);
  EXPECT_EQ(radio.uplink_counters(1).delivered, 1u);
  EXPECT_EQ(radio.downlink_counters(1).sent, 1u);
  EXPECT_EQ(radio.uplink_counters(0).sent, 0u);
}

TEST(ExternalClients, PacketsLostByTheRadioNeverReachTheDrone) {
  UdpBridge bridge("127.0.0.1", 0, 1);
  const int base = bridge.port(0);
  dsl::RadioProfile p;
  p.loss = 1.0;
  Radio radio({p}, {0}, 1);
  ExternalClients ext(bridge);
  client::UdpLink link("udp://127.0.0.1:" + std::to_string(base));
  link.send(fw::CrtpPacket::make(fw::CrtpPort::Link, 1, {0}));
  dsl::SimTime now = 0;
  run_ticks(ext, radio, now, [&] { return ext.counters().uplink > 0; });
  EXPECT_EQ(ext.counters().uplink_lost, 1u);
  EXPECT_EQ(radio.uplink_counters(0).lost, 1u);
  EXPECT_EQ(radio.in_flight(), 0u);
}

}  // namespace
}  // namespace crazysim::rt
