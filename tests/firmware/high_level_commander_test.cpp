#include "firmware/high_level_commander.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"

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
    for (std::uint8_t byte : t) b_.push_back(byte);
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

namespace crazysim::fw {
namespace {

// Writes a poly4d piece into the trajectory memory via the memory port, as cflib does.
void upload(Crazyflie& cf, const Poly4d* pieces, int n, std::uint32_t offset) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(n) * 132);
  std::memcpy(bytes.data(), pieces, bytes.size());
  for (std::size_t at = 0; at < bytes.size(); at += 25) {
    const std::size_t len = std::min<std::size_t>(25, bytes.size() - at);
    std::vector<std::uint8_t> p = {0};
    const std::uint32_t addr = offset + static_cast<std::uint32_t>(at);
    for (int i = 0; i < 4; ++i) p.push_back(static_cast<std::uint8_t>(addr >> (8 * i)));
    p.insert(p.end(), bytes.begin() + static_cast<long>(at),
             bytes.begin() + static_cast<long>(at + len));
    cf.receive(CrtpPacket::make(CrtpPort::Mem, 2, p.data(), p.size()));
  }
}

TEST(HlcTrajectory, DefineFromMemoryStartRelativeReversedTimescale) {
  Crazyflie cf{PlatformConfig{}};
  // One 2 s piece: x = 0.5 t (c1 = 0.5), z = 1.
  Poly4d piece;
  piece.p[0][1] = 0.5f;
  piece.p[2][0] = 1.0f;
  piece.duration = 2.0f;
  upload(cf, &piece, 1, 0);
  float c1;
  std::memcpy(&c1, cf.stack().hlc.memory.bytes.data() + 4, 4);
  EXPECT_FLOAT_EQ(c1, 0.5f);  // x c1 is the second float of the piece
  // cflib: struct.pack('<BBBBIB', DEFINE_TRAJECTORY, id, location, type, offset, n_pieces)
  Packer def;
  def.u8(6).u8(3).u8(1).u8(0).u8(0).u8(0).u8(0).u8(0).u8(1);
  EXPECT_EQ(def.size(), 9u);
  cf.outbox().clear();
  cf.receive(def.packet());
  ASSERT_EQ(cf.outbox().size(), 1u);
  EXPECT_EQ(cf.outbox()[0].data[3], 0);
  HighLevelCommander& hlc = cf.stack().hlc;
  hlc.pos = {1.0f, 1.0f, 1.0f};
  // START_TRAJECTORY_2 '<BBBBBBf': cmd, group, relative, relYaw, reversed, id, timescale
  Packer start;
  start.u8(13).u8(0).u8(1).u8(0).u8(0).u8(3).f(2.0f);
  EXPECT_EQ(start.size(), 10u);
  EXPECT_EQ(hlc.handle(start.packet(), 10.0f), 0);
  TrajEval e = hlc.planner.current_goal(12.0f);  // timescale 2: half-way at 2 s
  EXPECT_NEAR(e.pos.x, 1.5f, 1e-5);              // shifted to start at the setpoint
  EXPECT_NEAR(e.pos.z, 1.0f, 1e-5);
  EXPECT_NEAR(e.vel.x, 0.25f, 1e-5);
  EXPECT_FALSE(hlc.planner.is_finished(13.9f));
  EXPECT_TRUE(hlc.planner.is_finished(14.0f));
  // Reversed, absolute: runs from the end (x = 1) back to x = 0.
  Packer rev;
  rev.u8(13).u8(0).u8(0).u8(0).u8(1).u8(3).f(1.0f);
  EXPECT_EQ(hlc.handle(rev.packet(), 20.0f), 0);
  EXPECT_NEAR(hlc.planner.current_goal(20.0f).pos.x, 1.0f, 1e-5);
  EXPECT_NEAR(hlc.planner.current_goal(21.0f).pos.x, 0.5f, 1e-5);
  EXPECT_NEAR(hlc.planner.current_goal(21.0f).vel.x, -0.5f, 1e-5);
}

TEST(HlcTrajectory, ErrorCodes) {
  HighLevelCommander hlc;
  Packer def31;
  def31.u8(6).u8(31).u8(1).u8(0).u8(0).u8(0).u8(0).u8(0).u8(1);
  EXPECT_EQ(hlc.handle(def31.packet(), 0), kENOEXEC);
  Packer undefined;  // START_TRAJECTORY with an undefined id: silently 0
  undefined.u8(13).u8(0).u8(0).u8(0).u8(0).u8(7).f(1.0f);
  EXPECT_EQ(hlc.handle(undefined.packet(), 0), 0);
  EXPECT_TRUE(hlc.planner.is_stopped());
  Packer too_long;  // 40 pieces do not fit in 4096 bytes
  too_long.u8(6).u8(2).u8(1).u8(0).u8(0).u8(0).u8(0).u8(0).u8(40);
  EXPECT_NE(hlc.handle(too_long.packet(), 0), 0);
}

TEST(HlcSpiral, QuarterTurnCounterClockwise) {
  HighLevelCommander hlc;
  ASSERT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 0.0f), 0);
  hlc.pos = {0, 0, 1};
  // '<BBBBfffff': cmd, group, sideways, clockwise, phi, r0, rf, dz, duration
  Packer sp;
  sp.u8(11).u8(0).u8(0).u8(0).f(3.14159265f / 2).f(1.0f).f(1.0f).f(0.5f).f(2.0f);
  EXPECT_EQ(sp.size(), 24u);
  EXPECT_EQ(hlc.handle(sp.packet(), 5.0f), 0);
  const TrajEval end = hlc.planner.current_goal(7.0f);
  // Heading +x, centre 1 m to the left (0, 1): a quarter turn ends at (1, 1), 0.5 m higher.
  EXPECT_NEAR(end.pos.x, 1.0f, 1e-3);
  EXPECT_NEAR(end.pos.y, 1.0f, 1e-3);
  EXPECT_NEAR(end.pos.z, 1.5f, 1e-3);
  const TrajEval mid = hlc.planner.current_goal(6.0f);
  EXPECT_NEAR(std::hypot(mid.pos.x, mid.pos.y - 1.0f), 1.0f, 2e-3);
}

}  // namespace
}  // namespace crazysim::fw
