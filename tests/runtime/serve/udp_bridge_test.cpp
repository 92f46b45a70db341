#include "runtime/serve/udp_bridge.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "runtime/client/udp_link.h"

namespace crazysim::rt {
namespace {

struct Got {
  int drone;
  fw::CrtpPacket packet;
};

std::vector<Got> poll_for(UdpBridge& bridge, std::size_t want, int timeout_ms = 1000) {
  std::vector<Got> got;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (got.size() < want && std::chrono::steady_clock::now() < end) {
    bridge.wait(10000);
    bridge.poll([&](int d, const fw::CrtpPacket& p) { got.push_back({d, p}); });
  }
  return got;
}

TEST(UdpBridge, DatagramsBecomePacketsOnlyWhenOneToThirtyOneBytes) {
  fw::CrtpPacket p;
  const std::uint8_t one[] = {0xFF};
  ASSERT_TRUE(datagram_to_packet(one, 1, p));
  EXPECT_EQ(p.header, 0xFF);
  EXPECT_EQ(p.size, 0);
  EXPECT_TRUE(p.is_null());
  std::uint8_t big[40] = {0x3C, 1, 2, 3};
  ASSERT_TRUE(datagram_to_packet(big, 31, p));
  EXPECT_EQ(p.size, 30);
  EXPECT_EQ(p.data[1], 2);
  EXPECT_FALSE(datagram_to_packet(big, 32, p));
  EXPECT_FALSE(datagram_to_packet(big, 0, p));
}

TEST(UdpBridge, OnePortPerDroneAndRepliesToTheLatestSender) {
  UdpBridge bridge("127.0.0.1", 0, 3);
  const int base = bridge.port(0);
  EXPECT_EQ(bridge.uri(2), "udp://127.0.0.1:" + std::to_string(base + 2));
  client::UdpLink scan_socket("udp://127.0.0.1:" + std::to_string(base + 1));
  client::UdpLink connect_socket("udp://127.0.0.1:" + std::to_string(base + 1));
  client::UdpLink other("udp://127.0.0.1:" + std::to_string(base + 2));

  bridge.send(1, fw::CrtpPacket::make(fw::CrtpPort::Console, 0, {1}));  // no client yet
  EXPECT_EQ(bridge.counters(1).unsent, 1u);

  scan_socket.send(fw::CrtpPacket::make(fw::CrtpPort::Link, 1, {0}));
  auto got = poll_for(bridge, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].drone, 1);
  EXPECT_EQ(got[0].packet.port(), 15);
  bridge.send(1, fw::CrtpPacket::make(fw::CrtpPort::Link, 1, {42}));
  fw::CrtpPacket in;
  ASSERT_TRUE(scan_socket.receive(in, 1000));
  EXPECT_EQ(in.data[0], 42);

  // A second socket of the same client takes over.
  connect_socket.send(fw::CrtpPacket::make(fw::CrtpPort::Param, 0, {3}));
  other.send(fw::CrtpPacket::make(fw::CrtpPort::Param, 0, {3}));
  got = poll_for(bridge, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].drone, 1);
  EXPECT_EQ(got[1].drone, 2);
  bridge.send(1, fw::CrtpPacket::make(fw::CrtpPort::Param, 0, {7}));
  ASSERT_TRUE(connect_socket.receive(in, 1000));
  EXPECT_EQ(in.data[0], 7);
  EXPECT_FALSE(scan_socket.receive(in, 50));
  EXPECT_EQ(bridge.counters(1).received, 2u);
  EXPECT_EQ(bridge.counters(1).sent, 2u);
  EXPECT_EQ(bridge.counters(0).received, 0u);
}

TEST(UdpBridge, MalformedDatagramsAreCountedAndChangeNothing) {
  UdpBridge bridge("127.0.0.1", 0, 1);
  const int base = bridge.port(0);
  client::UdpLink good("udp://127.0.0.1:" + std::to_string(base));
  client::UdpLink bad("udp://127.0.0.1:" + std::to_string(base));
  good.send(fw::CrtpPacket::make(fw::CrtpPort::Link, 0, {1}));
  ASSERT_EQ(poll_for(bridge, 1).size(), 1u);
  bad.send_raw("", 0);
  std::vector<std::uint8_t> too_long(32, 0x3C), huge(1500, 0x20);
  bad.send_raw(too_long.data(), too_long.size());
  bad.send_raw(huge.data(), huge.size());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(poll_for(bridge, 1, 100).empty());
  EXPECT_EQ(bridge.counters(0).malformed, 3u);
  EXPECT_EQ(bridge.counters(0).received, 1u);
  bridge.send(0, fw::CrtpPacket::make(fw::CrtpPort::Link, 0, {9}));  // still to `good`
  fw::CrtpPacket in;
  ASSERT_TRUE(good.receive(in, 1000));
  EXPECT_EQ(in.data[0], 9);
}

TEST(UdpBridge, AFloodOnOnePortIsReadInBoundedBites) {
  UdpBridge bridge("127.0.0.1", 0, 2);
  const int base = bridge.port(0);
  client::UdpLink flood("udp://127.0.0.1:" + std::to_string(base));
  client::UdpLink calm("udp://127.0.0.1:" + std::to_string(base + 1));
  for (int i = 0; i < 200; ++i) flood.send(fw::CrtpPacket::make(fw::CrtpPort::Console, 0, {1}));
  calm.send(fw::CrtpPacket::make(fw::CrtpPort::Console, 0, {2}));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  int flooded = 0, calm_seen = 0;
  bridge.poll([&](int d, const fw::CrtpPacket&) { (d == 0 ? flooded : calm_seen)++; });
  EXPECT_EQ(flooded, UdpBridge::kMaxDatagramsPerPoll);
  EXPECT_EQ(calm_seen, 1);  // the other drone is served in the same poll
  for (int i = 0; i < 10; ++i)
    bridge.poll([&](int d, const fw::CrtpPacket&) { flooded += d == 0; });
  EXPECT_EQ(flooded, 200);
}

TEST(UdpBridge, BusyPortIsAClearError) {
  UdpBridge first("127.0.0.1", 0, 2);
  const int base = first.port(0);
  try {
    UdpBridge second("127.0.0.1", base + 1, 2);
    FAIL() << "bound a busy port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(base + 1)), std::string::npos) << e.what();
  }
  EXPECT_THROW(UdpBridge("not-an-address", base, 1), std::runtime_error);
}

// Base port 0: the kernel picks the first port and the bridge takes the next ones with it,
// holding them all, so two bridges (two servers, parallel tests) never share one.
TEST(UdpBridge, BasePortZeroTakesFreeConsecutivePorts) {
  UdpBridge a("127.0.0.1", 0, 4);
  UdpBridge b("127.0.0.1", 0, 4);
  EXPECT_GT(a.port(0), 0);
  EXPECT_GT(b.port(0), 0);
  EXPECT_EQ(a.port(3), a.port(0) + 3);
  EXPECT_TRUE(b.port(0) > a.port(3) || b.port(3) < a.port(0)) << a.port(0) << " " << b.port(0);
  EXPECT_EQ(a.uri(1), "udp://127.0.0.1:" + std::to_string(a.port(0) + 1));
  client::UdpLink link(a.uri(3));  // bound: a packet to the last port arrives
  link.send(fw::CrtpPacket::make(fw::CrtpPort::Link, 0, {1}));
  auto got = poll_for(a, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].drone, 3);
  EXPECT_THROW(UdpBridge("127.0.0.1", 0, 0), std::runtime_error);
  EXPECT_THROW(UdpBridge("127.0.0.1", 65535, 2), std::runtime_error);
}

TEST(UdpBridge, ScanFindsPortsThatAnswerAPoll) {
  UdpBridge bridge("127.0.0.1", 0, 3);  // drone 2 stays silent
  const int base = bridge.port(0);
  std::thread server([&] {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(800);
    while (std::chrono::steady_clock::now() < end) {
      bridge.wait(5000);
      bridge.poll([&](int d, const fw::CrtpPacket& p) {
        if (p.is_null() && d < 2)
          bridge.send(d, fw::CrtpPacket::make(fw::CrtpPort::Link, 3, nullptr, 0));
      });
    }
  });
  const auto found = client::scan_udp("127.0.0.1", base, 3, 100);
  server.join();
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], "udp://127.0.0.1:" + std::to_string(base));
  EXPECT_EQ(found[1], "udp://127.0.0.1:" + std::to_string(base + 1));
}

}  // namespace
}  // namespace crazysim::rt
