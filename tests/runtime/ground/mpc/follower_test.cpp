#include "runtime/ground/mpc/follower.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace crazysim::rt::mpc {
namespace {

float f32(const fw::CrtpPacket& p, int at) {
  float v;
  std::memcpy(&v, p.data.data() + at, 4);
  return v;
}

// The model of eq. (1) driven by the packets themselves: what a drone would do if its
// attitude loop were exactly the first-order lag. Checks every sign and unit of the wire.
struct PacketPlant {
  ModelConfig model;
  double mass_kg = 0.028;
  State x = State::Zero();
  double roll_c = 0, pitch_c = 0, yaw_rate = 0, thrust = 0;  // rad, rad, rad/s, m/s^2
  bool unlocked = false;

  void receive(const fw::CrtpPacket& p) {
    if (p.port() != 3) return;
    const double deg = M_PI / 180;
    const unsigned pwm = p.data[12] | (p.data[13] << 8);
    if (!unlocked) {
      unlocked = pwm == 0;
      return;
    }
    roll_c = f32(p, 0) * deg;
    pitch_c = -f32(p, 4) * deg;   // legacy frame back to the model's pitch
    yaw_rate = -f32(p, 8) * deg;  // the firmware negates the yaw rate
    thrust = pwm / 65535.0 * 0.12 * 4 / mass_kg;
  }
  void step(double dt) {
    const Input u(roll_c, pitch_c, x[8], thrust);
    const State f = dynamics(model, x, u);
    x += dt * f;
    x[8] += dt * yaw_rate;
  }
};

TEST(MpcFollower, FliesTheCircleThroughItsPackets) {
  dsl::TrajectorySpec s;
  s.kind = dsl::TrajectorySpec::Kind::Circle;
  s.radius_m = 1;
  s.omega_rps = 0.75;
  s.ramp_per_s = 0.5;
  s.offset_m = {0, 0, 1};
  auto traj = std::make_shared<Trajectory>(s);
  FollowerConfig c;
  const dsl::SimTime start = 2 * dsl::kUsPerSecond, end = 14 * dsl::kUsPerSecond;
  MpcFollower f(c, traj, start, end);
  PacketPlant plant;
  plant.x[0] = 1.1;  // the circle starts at (1, 0, 1)
  plant.x[2] = 0.9;
  plant.x[8] = 0.3;  // yawed: the yaw command brings it back to the reference
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 0.5e-3);
  std::vector<fw::CrtpPacket> sent;
  double worst_late = 0;
  for (dsl::SimTime now = 0; now <= 15 * dsl::kUsPerSecond; now += 1000) {
    if (now % 10000 == 0) {
      const Eigen::Quaterniond q = Eigen::AngleAxisd(plant.x[8], Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(plant.x[7], Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(plant.x[6], Eigen::Vector3d::UnitX());
      f.add_pose(now, plant.x.segment<3>(0) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
                 q);
    }
    for (const auto& p : f.tick(now)) {
      sent.push_back(p);
      plant.receive(p);
    }
    if (plant.unlocked) plant.step(1e-3);
    if (now > 8 * dsl::kUsPerSecond && now < end)
      worst_late =
          std::max(worst_late, (plant.x.segment<3>(0) - f.reference(now).position_m).norm());
  }
  ASSERT_GE(sent.size(), 3u);
  // Zero thrust first, then the first command, at the follow's start.
  EXPECT_EQ(sent[0].port(), 3);
  EXPECT_EQ(sent[0].data[12] | (sent[0].data[13] << 8), 0);
  EXPECT_EQ(sent[1].port(), 3);
  EXPECT_GT(sent[1].data[12] | (sent[1].data[13] << 8), 20000);
  // 100 Hz for 12 s, then notifySetpointsStop once.
  EXPECT_EQ(sent.size(), 1u + 1200u + 1u);
  EXPECT_EQ(sent.back().port(), 7);
  EXPECT_EQ(sent.back().channel(), 1);
  EXPECT_TRUE(f.done());
  EXPECT_EQ(f.stats().failed_solves, 0);
  EXPECT_LT(worst_late, 0.03);
  EXPECT_NEAR(plant.x[8], 0, 0.02);
}

// A hover whose plant lifts 1 % more than the ground station's thrust map says (as the
// simulated drone does: it hovers at 38450 PWM where the firmware's map gives 38839): the
// height offset it leaves, measured over the last 10 s of a 30 s hold at 1 m.
double hover_offset(double horizon_s, double disturbance_tau_s) {
  dsl::TrajectorySpec s;
  s.kind = dsl::TrajectorySpec::Kind::Circle;
  s.radius_m = 0;
  s.omega_rps = 0.1;
  s.offset_m = {0, 0, 1};
  auto traj = std::make_shared<Trajectory>(s);
  FollowerConfig c;
  c.mpc.horizon_s = horizon_s;
  c.disturbance_tau_s = disturbance_tau_s;
  MpcFollower f(c, traj, 0, 0);
  PacketPlant plant;
  plant.mass_kg = 0.028 / 1.01;
  plant.x[2] = 1;
  double worst = 0;
  for (dsl::SimTime now = 0; now <= 30 * dsl::kUsPerSecond; now += 1000) {
    if (now % 10000 == 0) {
      const Eigen::Quaterniond q = Eigen::AngleAxisd(plant.x[8], Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(plant.x[7], Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(plant.x[6], Eigen::Vector3d::UnitX());
      f.add_pose(now, plant.x.segment<3>(0), q);
    }
    for (const auto& p : f.tick(now)) plant.receive(p);
    if (plant.unlocked) plant.step(1e-3);
    if (now > 20 * dsl::kUsPerSecond) worst = std::max(worst, std::abs(plant.x[2] - 1));
  }
  return worst;
}

TEST(MpcFollower, HoldsItsHeightWhenTheThrustMapIsOff) {
  // Without the estimate of the unmodelled acceleration: 1 % of g over the MPC's height
  // stiffness (0.39 / s^2 with a 0.2 s horizon, 3.8 / s^2 with 1 s).
  EXPECT_GT(hover_offset(0.2, 0), 0.15);
  EXPECT_GT(hover_offset(1, 0), 0.015);
  // With it (the default), whatever the horizon.
  EXPECT_LT(hover_offset(0.2, FollowerConfig{}.disturbance_tau_s), 0.005);
  EXPECT_LT(hover_offset(1, FollowerConfig{}.disturbance_tau_s), 0.005);
}

TEST(MpcFollower, WaitsForAPoseAndStopsOnRequest) {
  dsl::TrajectorySpec s;
  auto traj = std::make_shared<Trajectory>(s);
  MpcFollower f(FollowerConfig{}, traj, 0, 0);
  EXPECT_TRUE(f.tick(0).empty());  // no pose yet: nothing to send
  EXPECT_EQ(f.stats().skipped_no_pose, 1);
  f.stop();
  EXPECT_TRUE(f.tick(1000).empty());  // never unlocked: no stop needed
  EXPECT_TRUE(f.done());
}

}  // namespace
}  // namespace crazysim::rt::mpc
