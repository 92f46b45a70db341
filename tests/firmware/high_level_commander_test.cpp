#include "firmware/high_level_commander.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace crazysim::fw {
namespace {

// Packs little-endian fields as Python's struct.pack('<...') does in cflib.
class Packer {
 public:
  Packer& u8(std::uint8_t v) {
    b_.push_back(v);
    return *this;
  }
  Packer& f(float v) {
    std::uint8_t t[4];
    std::memcpy(t, &v, 4);
    b_.insert(b_.end(), t, t + 4);
    return *this;
  }
  CrtpPacket packet() const {
    return CrtpPacket::make(CrtpPort::HighLevelCommander, 0, b_.data(), b_.size());
  }
  std::size_t size() const { return b_.size(); }

 private:
  std::vector<std::uint8_t> b_;
};

// cflib: struct.pack('<BBff?f', COMMAND_TAKEOFF_2, group_mask, height, yaw, use_current_yaw, d)
CrtpPacket takeoff2(float h, float d, std::uint8_t group = 0) {
  return Packer().u8(7).u8(group).f(h).f(0.0f).u8(1).f(d).packet();
}

TEST(HlcDecode, Takeoff2LayoutFromCflib) {
  Packer p;
  p.u8(7).u8(0).f(1.0f).f(0.0f).u8(1).f(2.0f);
  EXPECT_EQ(p.size(), 15u);
  HighLevelCommander hlc;
  hlc.pos = {0.2f, -0.1f, 0.0f};
  EXPECT_EQ(hlc.handle(p.packet(), 1.0f), 0);
  EXPECT_EQ(hlc.planner.state(), TrajectoryState::Flying);
  const TrajEval e = hlc.planner.current_goal(3.0f);
  EXPECT_NEAR(e.pos.z, 1.0f, 1e-5);
  EXPECT_NEAR(e.pos.x, 0.2f, 1e-6);  // takeoff keeps x, y
  EXPECT_NEAR(hlc.planner.current_goal(2.0f).pos.z, 0.5f, 1e-5);
}

TEST(HlcDecode, GoTo2LayoutAndRelative) {
  HighLevelCommander hlc;
  ASSERT_EQ(hlc.handle(takeoff2(1.0f, 2.0f), 0.0f), 0);
  // cflib: struct.pack('<BBBBfffff', COMMAND_GO_TO_2, group, relative, linear, x, y, z, yaw, d)
  Packer g;
  g.u8(12).u8(0).u8(0).u8(0).f(0.5f).f(0.0f).f(1.0f).f(0.0f).f(2.0f);
  EXPECT_EQ(g.size(), 24u);
  EXPECT_EQ(hlc.handle(g.packet(), 5.0f), 0);
  EXPECT_NEAR(hlc.planner.current_goal(7.0f).pos.x, 0.5f, 1e-5);
  Packer rel;  // relative go_to by +0.25 in y
  rel.u8(12).u8(0).u8(1).u8(0).f(0.0f).f(0.25f).f(0.0f).f(0.0f).f(1.0f);
  EXPECT_EQ(hlc.handle(rel.packet(), 8.0f), 0);
  const TrajEval e = hlc.planner.current_goal(9.5f);
  EXPECT_NEAR(e.pos.x, 0.5f, 1e-4);
  EXPECT_NEAR(e.pos.y, 0.25f, 1e-4);
}

TEST(HlcDecode, OldGoToWithoutLinearByte) {
  HighLevelCommander hlc;
  ASSERT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 0.0f), 0);
  Packer g;  // '<BBBfffff'
  g.u8(4).u8(0).u8(0).f(-0.5f).f(0.0f).f(1.0f).f(0.0f).f(1.0f);
  EXPECT_EQ(g.size(), 23u);
  EXPECT_EQ(hlc.handle(g.packet(), 2.0f), 0);
  EXPECT_NEAR(hlc.planner.current_goal(3.0f).pos.x, -0.5f, 1e-5);
}

TEST(HlcDecode, Land2StopAndStates) {
  HighLevelCommander hlc;
  Packer land;
  land.u8(8).u8(0).f(0.0f).f(0.0f).u8(1).f(2.0f);
  EXPECT_EQ(hlc.handle(land.packet(), 0.0f), 1);  // planner refuses: idle
  ASSERT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 0.0f), 0);
  EXPECT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 0.5f), 1);  // takeoff only from idle
  EXPECT_EQ(hlc.handle(land.packet(), 2.0f), 0);
  EXPECT_EQ(hlc.planner.state(), TrajectoryState::Landing);
  EXPECT_EQ(hlc.handle(Packer().u8(3).u8(0).packet(), 2.5f), 0);  // STOP
  EXPECT_TRUE(hlc.planner.is_stopped());
}

TEST(HlcDecode, GroupMask) {
  HighLevelCommander hlc;
  EXPECT_EQ(hlc.handle(takeoff2(1.0f, 1.0f, 0x02), 0.0f), 0);
  EXPECT_TRUE(hlc.planner.is_stopped());  // default groupmask 0: only mask-0 commands apply
  EXPECT_EQ(hlc.handle(Packer().u8(0).u8(0x06).packet(), 0.0f), 0);  // SET_GROUP_MASK
  EXPECT_EQ(hlc.groupMask, 0x06);
  EXPECT_EQ(hlc.handle(takeoff2(1.0f, 1.0f, 0x02), 0.0f), 0);
  EXPECT_FALSE(hlc.planner.is_stopped());
}

TEST(HlcDecode, TakeoffWithVelocityUsesVtoff) {
  HighLevelCommander hlc;
  // '<BBf?f?f': cmd, group, height, relative, yaw, useCurrentYaw, velocity (0 = default)
  Packer p;
  p.u8(9).u8(0).f(1.0f).u8(0).f(0.0f).u8(1).f(0.0f);
  EXPECT_EQ(p.size(), 16u);
  EXPECT_EQ(hlc.handle(p.packet(), 0.0f), 0);
  EXPECT_FALSE(hlc.planner.is_finished(1.99f));  // 1 m at 0.5 m/s = 2 s
  EXPECT_TRUE(hlc.planner.is_finished(2.0f));
}

TEST(HlcReply, EchoesThreeBytesAndResult) {
  HighLevelCommander hlc;
  const CrtpPacket in = Packer().u8(99).u8(1).u8(2).u8(3).packet();
  const std::uint8_t r = hlc.handle(in, 0.0f);
  EXPECT_EQ(r, kENOEXEC);
  const CrtpPacket out = HighLevelCommander::reply(in, r);
  EXPECT_EQ(out.header, in.header);
  ASSERT_EQ(out.size, 4);
  EXPECT_EQ(out.data[0], 99);
  EXPECT_EQ(out.data[1], 1);
  EXPECT_EQ(out.data[2], 2);
  EXPECT_EQ(out.data[3], kENOEXEC);
}

TEST(HlcSetpoint, IdleNullThenAbsoluteModes) {
  HighLevelCommander hlc;
  state_t st;
  st.position.z = 0.01f;
  setpoint_t sp;
  ASSERT_TRUE(hlc.get_setpoint(&sp, st, 10));
  EXPECT_EQ(sp.thrust, 0);
  EXPECT_EQ(sp.mode.z, modeDisable);
  EXPECT_NEAR(hlc.pos.z, 0.01f, 1e-7);  // idle: the plan will start from the state
  ASSERT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 0.02f), 0);
  ASSERT_TRUE(hlc.get_setpoint(&sp, st, 2020));
  EXPECT_EQ(sp.mode.x, modeAbs);
  EXPECT_EQ(sp.mode.z, modeAbs);
  EXPECT_EQ(sp.mode.yaw, modeAbs);
  EXPECT_EQ(sp.mode.roll, modeDisable);
  EXPECT_NEAR(sp.position.z, 1.0f, 1e-5);
  hlc.disable();
  EXPECT_FALSE(hlc.get_setpoint(&sp, st, 2030));
}

}  // namespace
}  // namespace crazysim::fw
