// planner.c (with pptraj.c) of the vendored release against crazysim's Planner: a takeoff,
// then go_to commands given mid-flight (absolute and relative, smooth and linear, with
// turns, the start yaw outside [-pi, pi] too), each planned from the goal of the moment
// (plan_go_to -> plan_current_goal -> plan_go_to_from). The new piece must start from the
// evaluation's body rate omega.z (z_body.z * dyaw), not the yaw's own rate. Compared: the
// goal's position, velocity, acceleration, yaw and omega at many times: bit-exact (the
// same arithmetic: pptraj's closed-form coefficients, Horner's rule on the derivatives).
// And uploaded trajectories (several pieces, a timescale, shifts, forwards and reversed)
// through piecewise_eval and piecewise_eval_reversed: bit-exact too.
#include "firmware/planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "tests/firmware/differential/real_firmware.h"

namespace crazysim::test {
namespace {

// pptraj.h's struct vec and struct traj_eval (all floats: the same on every ABI).
struct RealVec {
  float x, y, z;
};
struct RealTrajEval {
  RealVec pos, vel, acc, jerk, omega;
  float yaw;
};
static_assert(sizeof(RealTrajEval) == 64);

// struct planner is opaque here: the real functions get storage well above its size
// (state, type, reversed, a pointer, the planned piecewise_traj and one poly4d: < 256).
struct alignas(16) RealPlanner {
  unsigned char bytes[1024] = {};
};

struct RealPlannerFns {
  void (*init)(RealPlanner*);
  int (*takeoff)(RealPlanner*, RealVec, float, float, float, float, float);
  int (*go_to)(RealPlanner*, bool, bool, RealVec, float, float, float);
  RealTrajEval (*current_goal)(RealPlanner*, float);
};

RealPlannerFns functions(const RealFirmware& fw) {
  RealPlannerFns f;
  f.init = fw.function<decltype(f.init)>("plan_init");
  f.takeoff = fw.function<decltype(f.takeoff)>("plan_takeoff");
  f.go_to = fw.function<decltype(f.go_to)>("plan_go_to");
  f.current_goal = fw.function<decltype(f.current_goal)>("plan_current_goal");
  return f;
}

struct Diffs {
  double pos = 0, vel = 0, acc = 0, yaw = 0, omega = 0;
  void add(const RealTrajEval& r, const fw::TrajEval& m) {
    auto d = [](RealVec a, fw::Vec3 b) {
      return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
    };
    pos = std::max(pos, static_cast<double>(d(r.pos, m.pos)));
    vel = std::max(vel, static_cast<double>(d(r.vel, m.vel)));
    acc = std::max(acc, static_cast<double>(d(r.acc, m.acc)));
    omega = std::max(omega, static_cast<double>(d(r.omega, m.omega)));
    yaw = std::max(yaw, static_cast<double>(std::fabs(r.yaw - m.yaw)));
  }
};

TEST(RealPlanner, GoToMidFlightStartsFromTheGoalsBodyRate) {
  REAL_FIRMWARE(fw);
  const auto real = functions(*fw);
  ASSERT_NE(real.init, nullptr);
  ASSERT_NE(real.go_to, nullptr);
  std::mt19937 rng(11);
  auto uniform = [&](float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
  };
  Diffs diffs;
  double start_rate_gap = 0;  // |omega.z - dyaw| at the go_to instants (what it is about)
  int evaluations = 0;
  for (int flight = 0; flight < 60; ++flight) {
    RealPlanner rp;
    real.init(&rp);
    fw::Planner mine;
    mine.init();
    const fw::Vec3 start{uniform(-1, 1), uniform(-1, 1), 0};
    const float yaw0 = uniform(-5, 5);  // beyond +-pi too
    const float takeoff_yaw = uniform(-4, 4);
    float t = uniform(0.5f, 2);
    ASSERT_EQ(real.takeoff(&rp, {start.x, start.y, start.z}, yaw0, 1.0f, takeoff_yaw, 2.0f, t), 0);
    ASSERT_EQ(mine.takeoff(start, yaw0, 1.0f, takeoff_yaw, 2.0f, t), 0);
    t += uniform(0.3f, 2.5f);
    for (int leg = 0; leg < 4; ++leg) {
      const bool relative = flight % 2 == 1;
      const bool linear = leg == 3 && flight % 3 == 0;
      const fw::Vec3 target{uniform(-1.5f, 1.5f), uniform(-1.5f, 1.5f), uniform(0.3f, 1.5f)};
      const float yaw = uniform(-6, 6);
      const float duration = uniform(0.8f, 3);
      const fw::TrajEval before = mine.current_goal(t);
      start_rate_gap =
          std::max(start_rate_gap, static_cast<double>(std::fabs(before.omega.z - before.dyaw)));
      ASSERT_EQ(real.go_to(&rp, relative, linear, {target.x, target.y, target.z}, yaw, duration, t),
                0);
      ASSERT_EQ(mine.go_to(relative, linear, target, yaw, duration, t), 0);
      // Mid-flight of this leg: the next go_to comes before it ends (the last one runs out).
      const float next = t + (leg < 3 ? uniform(0.2f, 0.9f) * duration : duration + 1);
      for (int k = 0; k <= 40; ++k) {
        const float te = t + (next - t) * k / 40.0f;
        diffs.add(real.current_goal(&rp, te), mine.current_goal(te));
        ++evaluations;
      }
      t = next;
    }
  }
  std::cout << evaluations << " evaluations; max differences: position " << diffs.pos
            << " m, velocity " << diffs.vel << " m/s, acceleration " << diffs.acc << " m/s^2, yaw "
            << diffs.yaw << " rad, omega " << diffs.omega
            << " rad/s; the largest |omega.z - dyaw| at a go_to: " << start_rate_gap << " rad/s\n";
  EXPECT_EQ(diffs.pos, 0);
  EXPECT_EQ(diffs.vel, 0);
  EXPECT_EQ(diffs.acc, 0);
  EXPECT_EQ(diffs.yaw, 0);
  EXPECT_EQ(diffs.omega, 0);
  EXPECT_GT(start_rate_gap, 0.05);  // the sequences do exercise it
}

// pptraj.h's struct piecewise_traj; its pieces are struct poly4d, the same floats as
// fw::Poly4d (p[4][8], duration).
struct RealPiecewise {
  float t_begin;
  float timescale;
  RealVec shift;
  float shift_yaw;
  unsigned char n_pieces;
  const fw::Poly4d* pieces;
};
static_assert(sizeof(fw::Poly4d) == 33 * sizeof(float));

TEST(RealPlanner, UploadedTrajectoriesEvaluateAlike) {
  REAL_FIRMWARE(fw);
  using Eval = RealTrajEval (*)(const RealPiecewise*, float);
  const auto forward = fw->function<Eval>("piecewise_eval");
  const auto reversed = fw->function<Eval>("piecewise_eval_reversed");
  ASSERT_NE(forward, nullptr);
  ASSERT_NE(reversed, nullptr);
  std::mt19937 rng(8);
  auto uniform = [&](float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
  };
  Diffs diffs;
  int evaluations = 0;
  for (int n = 0; n < 200; ++n) {
    fw::Poly4d pieces[5];
    const int count = 1 + n % 5;
    for (int i = 0; i < count; ++i) {
      pieces[i].duration = uniform(0.3f, 2.5f);
      for (auto& axis : pieces[i].p) {
        for (int k = 0; k < fw::kPpCoeffs; ++k) axis[k] = uniform(-1, 1) / (1 + k * k);
      }
    }
    fw::PiecewiseTraj mine;
    mine.t_begin = uniform(0, 100);
    mine.timescale = n % 3 == 0 ? 1.0f : uniform(0.4f, 2.5f);
    mine.shift = {uniform(-2, 2), uniform(-2, 2), uniform(-1, 1)};
    mine.shift_yaw = n % 4 == 0 ? 0.0f : uniform(-5, 5);
    mine.n_pieces = static_cast<std::uint8_t>(count);
    mine.pieces = pieces;
    const RealPiecewise real{
        mine.t_begin,   mine.timescale, {mine.shift.x, mine.shift.y, mine.shift.z},
        mine.shift_yaw, mine.n_pieces,  pieces};
    const float total = fw::piecewise_duration(mine);
    for (int k = 0; k <= 100; ++k) {
      const float t = mine.t_begin - 0.2f + (total + 0.5f) * k / 100.0f;
      diffs.add(forward(&real, t), fw::piecewise_eval(mine, t));
      diffs.add(reversed(&real, t), fw::piecewise_eval_reversed(mine, t));
      evaluations += 2;
    }
  }
  std::cout << evaluations << " evaluations; max differences: position " << diffs.pos
            << " m, velocity " << diffs.vel << " m/s, acceleration " << diffs.acc << " m/s^2, yaw "
            << diffs.yaw << " rad, omega " << diffs.omega << " rad/s\n";
  EXPECT_EQ(diffs.pos, 0);
  EXPECT_EQ(diffs.vel, 0);
  EXPECT_EQ(diffs.acc, 0);
  EXPECT_EQ(diffs.yaw, 0);
  EXPECT_EQ(diffs.omega, 0);
}

}  // namespace
}  // namespace crazysim::test
