#include "firmware/high_level_commander.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/pptraj_compressed.h"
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

// '<BBBBfffff': cmd, group, sideways, clockwise, phi, r0, rf, dz, duration
CrtpPacket spiral(bool sideways, bool clockwise, float phi, float r0, float rf, float dz, float d) {
  Packer sp;
  sp.u8(11).u8(0).u8(sideways).u8(clockwise).f(phi).f(r0).f(rf).f(dz).f(d);
  EXPECT_EQ(sp.size(), 24u);
  return sp.packet();
}

TEST(HlcSpiral, QuarterTurnCounterClockwiseIsOnePieceFromTheLastSetpoint) {
  HighLevelCommander hlc;
  ASSERT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 0.0f), 0);
  hlc.pos = {0, 0, 1};  // the last setpoint handed out (not the plan's current goal)
  EXPECT_EQ(hlc.handle(spiral(false, false, kPi / 2, 1.0f, 1.0f, 0.5f, 2.0f), 5.0f), 0);
  EXPECT_EQ(hlc.planner.trajectory().n_pieces, 1);
  EXPECT_FLOAT_EQ(hlc.planner.trajectory().pieces[0].duration, 2.0f);
  const TrajEval start = hlc.planner.current_goal(5.0f);
  EXPECT_NEAR(start.vel.x, kPi / 4, 1e-4);  // r w = 1 m * (pi/2) / 2 s, along the heading
  EXPECT_NEAR(start.vel.z, 0.25f, 1e-5);
  EXPECT_NEAR(start.acc.y, kPi * kPi / 16, 1e-3);  // r w^2 towards the centre (left)
  const TrajEval end = hlc.planner.current_goal(7.0f);
  // Heading +x, centre 1 m to the left (0, 1): a quarter turn ends at (1, 1), 0.5 m higher.
  EXPECT_NEAR(end.pos.x, 1.0f, 1e-4);
  EXPECT_NEAR(end.pos.y, 1.0f, 1e-4);
  EXPECT_NEAR(end.pos.z, 1.5f, 1e-4);
  EXPECT_NEAR(end.yaw, kPi / 2, 1e-4);
  EXPECT_NEAR(end.vel.y, kPi / 4, 1e-4);
  // One 7th-order piece is not a circle: half-way it is 7 mm outside (the real one too).
  const TrajEval mid = hlc.planner.current_goal(6.0f);
  EXPECT_NEAR(std::hypot(mid.pos.x, mid.pos.y - 1.0f), 1.007f, 1e-3);
}

TEST(HlcSpiral, ClockwiseSidewaysAndSaturation) {
  HighLevelCommander hlc;
  hlc.pos = {0, 0, 1};
  // Sideways, clockwise: the centre is along the heading (+x) at r0; the drone faces it.
  ASSERT_EQ(hlc.handle(spiral(true, true, kPi, 1.0f, 1.0f, 0.0f, 4.0f), 0.0f), 0);
  const TrajEval half = hlc.planner.current_goal(4.0f);
  EXPECT_NEAR(half.pos.x, 2.0f, 1e-4);  // half a turn around (1, 0)
  EXPECT_NEAR(half.pos.y, 0.0f, 1e-4);
  EXPECT_NEAR(half.yaw, -kPi, 1e-4);  // clockwise: the yaw decreases
  // An angle beyond 2 pi saturates; a negative radius reads as 0 (no motion in the plane).
  hlc.pos = {0, 0, 1};
  hlc.yaw = 0;
  ASSERT_EQ(hlc.handle(spiral(false, false, 10.0f, -1.0f, -1.0f, 1.0f, 2.0f), 10.0f), 0);
  const TrajEval e = hlc.planner.current_goal(12.0f);
  EXPECT_NEAR(e.yaw, 2 * kPi, 1e-4);
  EXPECT_NEAR(e.pos.x, 0.0f, 1e-5);
  EXPECT_NEAR(e.pos.z, 2.0f, 1e-5);
}

// cflib's TAKEOFF (1) and LAND (2), deprecated: '<BBff' cmd, group, height, duration.
TEST(HlcDecode, DeprecatedTakeoffAndLandLayouts) {
  HighLevelCommander hlc;
  hlc.pos = {0.3f, 0, 0};
  hlc.yaw = 1.0f;
  Packer to;
  to.u8(1).u8(0).f(0.8f).f(2.0f);
  EXPECT_EQ(to.size(), 10u);
  EXPECT_EQ(hlc.handle(to.packet(), 0.0f), 0);
  EXPECT_EQ(hlc.planner.state(), TrajectoryState::Flying);
  const TrajEval up = hlc.planner.current_goal(2.0f);
  EXPECT_NEAR(up.pos.z, 0.8f, 1e-5);
  EXPECT_NEAR(up.pos.x, 0.3f, 1e-6);
  EXPECT_NEAR(up.yaw, 0.0f, 1e-5);  // the hover yaw is 0
  hlc.pos = up.pos;
  hlc.yaw = up.yaw;
  Packer ld;
  ld.u8(2).u8(0).f(0.0f).f(1.0f);
  EXPECT_EQ(hlc.handle(ld.packet(), 3.0f), 0);
  EXPECT_EQ(hlc.planner.state(), TrajectoryState::Landing);
  EXPECT_NEAR(hlc.planner.current_goal(4.0f).pos.z, 0.0f, 1e-5);
  EXPECT_EQ(hlc.handle(ld.packet(), 3.5f), 1);  // already landing
}

TEST(HlcBlocked, OnlyGroupMaskStopAndDefineAreObeyed) {
  HighLevelCommander hlc;
  ASSERT_EQ(hlc.handle(takeoff2(1.0f, 2.0f), 0.0f), 0);
  hlc.set_blocked(true);  // the supervisor says it cannot fly: the running plan stops
  EXPECT_TRUE(hlc.planner.is_stopped());
  EXPECT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 1.0f), kEBUSY);
  Packer old_to;
  old_to.u8(1).u8(0).f(0.8f).f(2.0f);
  EXPECT_EQ(hlc.handle(old_to.packet(), 1.0f), kEBUSY);
  EXPECT_EQ(hlc.handle(spiral(false, false, 1, 1, 1, 0, 1), 1.0f), kEBUSY);
  Packer g;
  g.u8(12).u8(0).u8(0).u8(0).f(0.5f).f(0.0f).f(1.0f).f(0.0f).f(2.0f);
  EXPECT_EQ(hlc.handle(g.packet(), 1.0f), kEBUSY);
  Packer st;
  st.u8(13).u8(0).u8(0).u8(0).u8(0).u8(3).f(1.0f);
  EXPECT_EQ(hlc.handle(st.packet(), 1.0f), kEBUSY);
  EXPECT_EQ(hlc.handle(Packer().u8(0).u8(0x04).packet(), 1.0f), 0);  // SET_GROUP_MASK
  EXPECT_EQ(hlc.groupMask, 0x04);
  EXPECT_EQ(hlc.handle(Packer().u8(3).u8(0).packet(), 1.0f), 0);  // STOP
  Packer def;
  def.u8(6).u8(3).u8(1).u8(0).u8(0).u8(0).u8(0).u8(0).u8(1);
  EXPECT_EQ(hlc.handle(def.packet(), 1.0f), 0);  // DEFINE_TRAJECTORY
  EXPECT_EQ(hlc.memory.definitions[3].location, kTrajectoryLocationMem);
  EXPECT_EQ(hlc.handle(Packer().u8(14).u8(0).packet(), 1.0f), kENOEXEC);  // unknown
  hlc.set_blocked(false);
  EXPECT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 2.0f), 0);
}

TEST(HlcBlocked, BlockedUntilTheSupervisorSaysItCanFly) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  for (int i = 0; i < 150; ++i) cf.tick(in);
  cf.outbox().clear();
  cf.receive(takeoff2(1.0f, 1.0f));
  ASSERT_EQ(cf.outbox().size(), 1u);
  EXPECT_EQ(cf.outbox()[0].data[3], kEBUSY);  // Arming: not yet ready to fly
  for (int i = 0; i < 20; ++i) cf.tick(in);
  cf.outbox().clear();
  cf.receive(takeoff2(1.0f, 1.0f));
  EXPECT_EQ(cf.outbox()[0].data[3], 0);
}

// A compressed trajectory as pptraj_compressed.c reads it: the start point (mm, mm, mm,
// 1/10 deg as int16), then pieces: header (x, y, z, yaw storage types, 2 bits each), uint16
// duration in ms, the control points after the first; a piece of duration 0 ends it.
struct CompressedWriter {
  std::vector<std::uint8_t> b;
  CompressedWriter& i16(int v) {
    b.push_back(static_cast<std::uint8_t>(v & 0xFF));
    b.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFF));
    return *this;
  }
  CompressedWriter& u8(std::uint8_t v) {
    b.push_back(v);
    return *this;
  }
};

std::vector<std::uint8_t> two_piece_compressed() {
  CompressedWriter w;
  w.i16(100).i16(0).i16(500).i16(0);  // start (0.1, 0, 0.5), yaw 0
  // Piece 1, 1 s: x linear to 1100 mm, y constant, z constant, yaw linear to 900 (90 deg).
  w.u8(0x01 | (0 << 2) | (0 << 4) | (0x01 << 6)).i16(1000).i16(1100).i16(900);
  // Piece 2, 2 s: z as a cubic Bezier 500 -> 500, 1500, 1500 (a smooth climb to 1.5 m).
  w.u8(0x02 << 4).i16(2000).i16(500).i16(1500).i16(1500);
  w.u8(0).i16(0);  // the end
  return w.b;
}

TEST(HlcCompressed, PiecesEvaluateInOrderAndHoldTheEnd) {
  std::vector<std::uint8_t> mem = two_piece_compressed();
  CompressedTraj traj;
  compressed_load(&traj, mem.data(), static_cast<std::uint32_t>(mem.size()), 0);
  EXPECT_FLOAT_EQ(traj.duration, 3.0f);
  traj.t_begin = 10.0f;
  TrajEval e = compressed_eval(&traj, 10.5f);
  EXPECT_NEAR(e.pos.x, 0.6f, 1e-5);
  EXPECT_NEAR(e.vel.x, 1.0f, 1e-4);
  EXPECT_NEAR(e.pos.z, 0.5f, 1e-6);
  EXPECT_NEAR(e.yaw, kPi / 4, 1e-4);
  e = compressed_eval(&traj, 12.0f);  // half-way through the Bezier: (0.5+3*0.5+3*1.5+1.5)/8
  EXPECT_NEAR(e.pos.z, 1.0f, 1e-4);
  EXPECT_NEAR(e.pos.x, 1.1f, 1e-5);  // the second piece starts where the first ended
  EXPECT_NEAR(e.yaw, kPi / 2, 1e-4);
  e = compressed_eval(&traj, 20.0f);
  EXPECT_NEAR(e.pos.z, 1.5f, 1e-4);
  EXPECT_NEAR(e.vel.z, 0.0f, 1e-6);
  EXPECT_TRUE(compressed_is_finished(traj, 13.0f));
  e = compressed_eval(&traj, 10.25f);  // back in time: rewinds
  EXPECT_NEAR(e.pos.x, 0.35f, 1e-5);
}

TEST(HlcCompressed, StartFromMemoryRelativeAndRefusals) {
  Crazyflie cf{PlatformConfig{}};
  HighLevelCommander& hlc = cf.stack().hlc;
  const std::vector<std::uint8_t> bytes = two_piece_compressed();
  std::copy(bytes.begin(), bytes.end(), hlc.memory.bytes.begin() + 200);
  Packer def;  // id 4, memory, type 1 (compressed), offset 200
  def.u8(6).u8(4).u8(1).u8(1).u8(200).u8(0).u8(0).u8(0).u8(0);
  EXPECT_EQ(hlc.handle(def.packet(), 0.0f), 0);
  Packer scaled;
  scaled.u8(13).u8(0).u8(0).u8(0).u8(0).u8(4).f(2.0f);
  EXPECT_EQ(hlc.handle(scaled.packet(), 0.0f), kENOEXEC);  // timescale must be 1
  Packer reversed;
  reversed.u8(13).u8(0).u8(0).u8(0).u8(1).u8(4).f(1.0f);
  EXPECT_EQ(hlc.handle(reversed.packet(), 0.0f), kENOEXEC);
  hlc.pos = {1.0f, 2.0f, 0.0f};
  Packer rel;
  rel.u8(13).u8(0).u8(1).u8(0).u8(0).u8(4).f(1.0f);
  EXPECT_EQ(hlc.handle(rel.packet(), 5.0f), 0);
  EXPECT_TRUE(hlc.planner.is_compressed());
  EXPECT_EQ(hlc.planner.state(), TrajectoryState::Flying);
  const TrajEval s = hlc.planner.current_goal(5.0f);
  EXPECT_NEAR(s.pos.x, 1.0f, 1e-5);
  EXPECT_NEAR(s.pos.y, 2.0f, 1e-5);
  EXPECT_NEAR(s.pos.z, 0.0f, 1e-5);
  EXPECT_NEAR(hlc.planner.current_goal(8.0f).pos.z, 1.0f, 1e-4);
  // planner.c's plan_is_finished looks at the piecewise trajectory's pointer first: with no
  // piecewise plan since boot (none here: no take-off), a compressed one counts as
  // finished from its start (the real supervisor.info shows bit 9 while it flies).
  EXPECT_TRUE(hlc.planner.is_finished(7.9f));
  // After a piecewise plan (a take-off), its end is by time.
  hlc.planner.stop();
  EXPECT_EQ(hlc.handle(takeoff2(1.0f, 1.0f), 9.0f), 0);
  EXPECT_EQ(hlc.handle(rel.packet(), 11.0f), 0);
  EXPECT_FALSE(hlc.planner.is_finished(13.9f));
  EXPECT_TRUE(hlc.planner.is_finished(14.0f));
  // The deprecated START_TRAJECTORY ('<BBBBBf') flies it too.
  Packer old;
  old.u8(5).u8(0).u8(0).u8(0).u8(4).f(1.0f);
  EXPECT_EQ(old.size(), 9u);
  EXPECT_EQ(hlc.handle(old.packet(), 20.0f), 0);
  EXPECT_NEAR(hlc.planner.current_goal(20.0f).pos.x, 0.1f, 1e-5);  // absolute
}

TEST(HlcTrajectory, RelativeYawTurnsAboutTheOriginOnlyWithRelativePosition) {
  Crazyflie cf{PlatformConfig{}};
  HighLevelCommander& hlc = cf.stack().hlc;
  // One 2 s piece from the origin: x = 0.5 t, yaw 0.
  Poly4d piece;
  piece.p[0][1] = 0.5f;
  piece.duration = 2.0f;
  std::memcpy(hlc.memory.bytes.data(), &piece, sizeof(float) * 32);
  std::memcpy(hlc.memory.bytes.data() + 128, &piece.duration, 4);
  Packer def;
  def.u8(6).u8(2).u8(1).u8(0).u8(0).u8(0).u8(0).u8(0).u8(1);
  ASSERT_EQ(hlc.handle(def.packet(), 0.0f), 0);
  hlc.pos = {1.0f, 1.0f, 1.0f};
  hlc.yaw = kPi / 2;
  // relative position and yaw: turned by +90 deg, then shifted: flies along +y.
  Packer both;
  both.u8(13).u8(0).u8(1).u8(1).u8(0).u8(2).f(1.0f);
  ASSERT_EQ(hlc.handle(both.packet(), 0.0f), 0);
  TrajEval e = hlc.planner.current_goal(2.0f);
  EXPECT_NEAR(e.pos.x, 1.0f, 1e-5);
  EXPECT_NEAR(e.pos.y, 2.0f, 1e-5);
  EXPECT_NEAR(e.yaw, kPi / 2, 1e-5);
  EXPECT_NEAR(e.vel.x, 0.0f, 1e-5);  // the velocity turned too
  EXPECT_NEAR(e.vel.y, 0.5f, 1e-5);
  e = hlc.planner.current_goal(3.0f);  // after the end: at rest there
  EXPECT_NEAR(e.pos.y, 2.0f, 1e-5);
  EXPECT_NEAR(e.vel.y, 0.0f, 1e-6);
  // relative yaw alone does nothing (the real one turns only a shifted trajectory).
  Packer yaw_only;
  yaw_only.u8(13).u8(0).u8(0).u8(1).u8(0).u8(2).f(1.0f);
  ASSERT_EQ(hlc.handle(yaw_only.packet(), 10.0f), 0);
  e = hlc.planner.current_goal(12.0f);
  EXPECT_NEAR(e.pos.x, 1.0f, 1e-5);
  EXPECT_NEAR(e.pos.y, 0.0f, 1e-5);
  EXPECT_NEAR(e.yaw, 0.0f, 1e-5);
}

}  // namespace
}  // namespace crazysim::fw
