#include "runtime/client/packets.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace crazysim::client::packets {
namespace {

std::vector<std::uint8_t> bytes(const fw::CrtpPacket& p) {
  return std::vector<std::uint8_t>(p.data.begin(), p.data.begin() + p.size);
}
float f32(const fw::CrtpPacket& p, int at) {
  float f;
  std::memcpy(&f, p.data.data() + at, 4);
  return f;
}

TEST(ClientPackets, TakeoffIsTakeoff2WithUseCurrentYaw) {
  const auto p = hl_takeoff(1.5, 2.0);
  EXPECT_EQ(p.port(), 8);
  EXPECT_EQ(p.channel(), 0);
  ASSERT_EQ(p.size, 15);  // '<BBff?f'
  EXPECT_EQ(p.data[0], 7);
  EXPECT_EQ(p.data[1], 0);
  EXPECT_FLOAT_EQ(f32(p, 2), 1.5f);
  EXPECT_FLOAT_EQ(f32(p, 6), 0.0f);
  EXPECT_EQ(p.data[10], 1);  // useCurrentYaw
  EXPECT_FLOAT_EQ(f32(p, 11), 2.0f);
  const auto q = hl_land(0.0, 3.0, 0.5, 4);
  EXPECT_EQ(q.data[0], 8);
  EXPECT_EQ(q.data[1], 4);
  EXPECT_FLOAT_EQ(f32(q, 6), 0.5f);
  EXPECT_EQ(q.data[10], 0);
}

TEST(ClientPackets, GoToStartAndDefineTrajectory) {
  const auto g = hl_go_to(1, 2, 3, 0.25, 4, true, true, 2);
  ASSERT_EQ(g.size, 24);  // '<BBBBfffff'
  EXPECT_EQ(bytes(g)[0], 12);
  EXPECT_EQ(g.data[1], 2);
  EXPECT_EQ(g.data[2], 1);
  EXPECT_EQ(g.data[3], 1);
  EXPECT_FLOAT_EQ(f32(g, 4), 1);
  EXPECT_FLOAT_EQ(f32(g, 16), 0.25f);
  EXPECT_FLOAT_EQ(f32(g, 20), 4);
  const auto s = hl_start_trajectory(5, 2.0, true, false, true, 0);
  ASSERT_EQ(s.size, 10);  // '<BBBBBBf'
  EXPECT_EQ(bytes(s), (std::vector<std::uint8_t>{13, 0, 1, 0, 1, 5, 0, 0, 0, 0x40}));
  const auto d = hl_define_trajectory(3, 0x102, 7);
  EXPECT_EQ(bytes(d), (std::vector<std::uint8_t>{6, 3, 1, 0, 0x02, 0x01, 0, 0, 7}));
  EXPECT_EQ(bytes(hl_stop(1)), (std::vector<std::uint8_t>{3, 1}));
  EXPECT_EQ(bytes(hl_set_group_mask(6)), (std::vector<std::uint8_t>{0, 6}));
}

TEST(ClientPackets, Setpoints) {
  const auto r = setpoint_rpyt(1, 2, 3, 40000);
  EXPECT_EQ(r.port(), 3);
  ASSERT_EQ(r.size, 14);
  EXPECT_FLOAT_EQ(f32(r, 4), -2);  // cflib negates pitch
  EXPECT_EQ(r.data[12] | (r.data[13] << 8), 40000);
  const auto h = setpoint_hover(0.1, 0.2, 10, 0.5);
  EXPECT_EQ(h.port(), 7);
  EXPECT_EQ(h.channel(), 0);
  ASSERT_EQ(h.size, 17);
  EXPECT_EQ(h.data[0], 5);
  EXPECT_FLOAT_EQ(f32(h, 13), 0.5f);
  EXPECT_EQ(setpoint_position(1, 2, 3, 90).data[0], 7);
  EXPECT_EQ(setpoint_velocity_world(1, 2, 3, 4).data[0], 1);
  EXPECT_EQ(setpoint_zdistance(1, 2, 3, 4).data[0], 2);
  EXPECT_EQ(setpoint_stop().size, 1);
  const auto n = notify_setpoints_stop(100);
  EXPECT_EQ(n.channel(), 1);
  EXPECT_EQ(bytes(n), (std::vector<std::uint8_t>{0, 100, 0, 0, 0}));
}

TEST(ClientPackets, Localization) {
  const auto p = ext_position(1, 2, 3);
  EXPECT_EQ(p.port(), 6);
  EXPECT_EQ(p.channel(), 0);
  EXPECT_EQ(p.size, 12);
  const auto q = ext_pose(1, 2, 3, {0, 0, 0, 1});
  EXPECT_EQ(q.channel(), 1);
  ASSERT_EQ(q.size, 29);
  EXPECT_EQ(q.data[0], 8);
  EXPECT_FLOAT_EQ(f32(q, 25), 1);
}

}  // namespace
}  // namespace crazysim::client::packets
