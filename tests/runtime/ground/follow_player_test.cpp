#include "runtime/ground/follow_player.h"

#include <gtest/gtest.h>

#include <cstring>

namespace crazysim::rt {
namespace {

dsl::Scenario one_drone_follow(dsl::Follow::By by) {
  dsl::Scenario s;
  s.file = "test.scn";
  s.duration = 4 * dsl::kUsPerSecond;
  s.radios.push_back(dsl::RadioProfile{});
  dsl::DroneSpec d;
  d.name = "cf1";
  s.drones.push_back(d);
  dsl::TrajectorySpec t;
  t.kind = dsl::TrajectorySpec::Kind::Circle;
  t.radius_m = 0.5;
  t.offset_m = {0, 0, 1};
  s.trajectories.push_back(t);
  dsl::Follow f;
  f.by = by;
  f.trajectory = 0;
  f.rate_hz = by == dsl::Follow::By::Stream ? 50 : 100;
  f.until = 3 * dsl::kUsPerSecond;
  s.timeline.push_back({1 * dsl::kUsPerSecond, {0}, false, f, {}});
  dsl::Land land;
  s.timeline.push_back({2 * dsl::kUsPerSecond, {0}, false, land, {}});  // ends the follow early
  return s;
}

std::vector<fw::CrtpPacket> fly(const dsl::Scenario& s, FollowPlayer& player) {
  Radio radio(s.radios, {0}, s.seed);
  std::vector<fw::CrtpPacket> got;
  for (dsl::SimTime now = 0; now <= s.duration; now += 1000) {
    if (now % 10000 == 0)
      player.add_pose(0, now, Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity());
    player.tick(now, radio);
    radio.deliver_uplink(now, [&](int, const fw::CrtpPacket& p) { got.push_back(p); });
    if (now == 1500000) {
      EXPECT_TRUE(player.reference(0, now).has_value());
    }
  }
  EXPECT_FALSE(player.reference(0, s.duration).has_value());
  return got;
}

TEST(FollowPlayer, StreamSendsPositionSetpointsUntilTheNextCommand) {
  const dsl::Scenario s = one_drone_follow(dsl::Follow::By::Stream);
  FollowPlayer player(s, "", {FollowDroneInfo{}});
  EXPECT_TRUE(player.diagnostics().empty());
  const auto got = fly(s, player);
  // 50 Hz from 1 s to just before 2 s, then notifySetpointsStop when `land` fires.
  ASSERT_EQ(got.size(), 51u);
  for (std::size_t i = 0; i + 1 < got.size(); ++i) {
    ASSERT_EQ(got[i].port(), 7);
    ASSERT_EQ(got[i].data[0], 7);  // position setpoint
  }
  float x;
  std::memcpy(&x, got[0].data.data() + 1, 4);
  EXPECT_FLOAT_EQ(x, 0.5f);  // the circle starts at centre + (r, 0, 0)
  EXPECT_EQ(got.back().port(), 7);
  EXPECT_EQ(got.back().channel(), 1);
}

TEST(FollowPlayer, MpcUnlocksThenStreamsAttitudeSetpoints) {
  const dsl::Scenario s = one_drone_follow(dsl::Follow::By::Mpc);
  FollowPlayer player(s, "", {FollowDroneInfo{}});
  const auto got = fly(s, player);
  ASSERT_EQ(got.size(), 1u + 100u + 1u);
  EXPECT_EQ(got[0].port(), 3);
  EXPECT_EQ(got[0].data[12] | (got[0].data[13] << 8), 0);
  EXPECT_EQ(got[1].port(), 3);
  EXPECT_EQ(got.back().port(), 7);
  EXPECT_EQ(player.mpc_stats().solves, 100);
  EXPECT_EQ(player.mpc_stats().failed_solves, 0);
}

TEST(FollowPlayer, PosesFromPackedMotionCaptureBroadcasts) {
  dsl::Scenario s = one_drone_follow(dsl::Follow::By::Mpc);
  dsl::DroneSpec second;
  second.name = "cf2";
  s.drones.push_back(second);
  s.timeline[0].targets = {1};  // only cf2 follows
  s.timeline[1].targets = {1};
  FollowPlayer player(s, "", {FollowDroneInfo{}, FollowDroneInfo{}});
  std::vector<MocapTarget> targets(2);
  targets[0].drone = 0;
  targets[0].radio_id = 10;
  targets[1].drone = 1;
  targets[1].radio_id = 11;
  player.set_mocap_targets(targets);
  Radio radio(s.radios, {0, 0}, 1);
  const dsl::SimTime t0 = dsl::kUsPerSecond;
  player.tick(t0, radio);  // the follow starts; no pose yet
  EXPECT_EQ(player.mpc_stats().skipped_no_pose, 1);
  const std::uint8_t ids[2] = {10, 11};
  const float pos[2][3] = {{0, 0, 1}, {0.5f, 0, 1}};
  const float quat[2][4] = {{0, 0, 0, 1}, {0, 0, 0, 1}};
  MocapPacket m;
  m.send_time = t0 + 5000;
  m.group = 0;
  m.packet = MotionCapture::ext_pose_packed(ids, pos, quat, 2);
  player.add_mocap(m);
  player.tick(t0 + 10000, radio);
  EXPECT_EQ(player.mpc_stats().solves, 1);
  int got = 0;
  radio.deliver_uplink(t0 + 20000, [&](int d, const fw::CrtpPacket& p) {
    EXPECT_EQ(d, 1);
    ++got;
  });
  EXPECT_EQ(got, 2);  // zero-thrust unlock, then the first setpoint
}

TEST(FollowPlayer, OnboardAsksForTheMemoryListFirst) {
  dsl::Scenario s = one_drone_follow(dsl::Follow::By::Onboard);
  FollowPlayer player(s, "", {FollowDroneInfo{}});
  EXPECT_TRUE(player.diagnostics().empty());
  Radio radio(s.radios, {0}, s.seed);
  player.tick(dsl::kUsPerSecond, radio);
  std::vector<fw::CrtpPacket> got;
  radio.deliver_uplink(dsl::kUsPerSecond + 10000,
                       [&](int, const fw::CrtpPacket& p) { got.push_back(p); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].port(), 4);
  EXPECT_EQ(got[0].data[0], 1);  // memory count
  EXPECT_TRUE(player.reference(0, dsl::kUsPerSecond).has_value());

  // A periodic shape without `until` has no end to upload.
  s.timeline[0].where = {5, 9, 30};
  std::get<dsl::Follow>(s.timeline[0].body).until = 0;
  FollowPlayer endless(s, "", {FollowDroneInfo{}});
  ASSERT_EQ(endless.diagnostics().size(), 1u);
  EXPECT_EQ(endless.diagnostics()[0].where.line, 5);
  EXPECT_NE(endless.diagnostics()[0].message.find("until"), std::string::npos);
}

TEST(FollowPlayer, BadTrajectoryIsALocatedError) {
  dsl::Scenario s = one_drone_follow(dsl::Follow::By::Mpc);
  s.trajectories[0].kind = dsl::TrajectorySpec::Kind::Polynomial;
  s.trajectories[0].file = "missing.csv";
  s.trajectories[0].where = {7, 12, 20};
  FollowPlayer player(s, "/nonexistent", {FollowDroneInfo{}});
  ASSERT_EQ(player.diagnostics().size(), 1u);
  EXPECT_EQ(player.diagnostics()[0].where.line, 7);
  EXPECT_NE(player.diagnostics()[0].message.find("missing.csv"), std::string::npos);
}

}  // namespace
}  // namespace crazysim::rt
