#include "runtime/ground/mpc/solver.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "tests/runtime/ground/mpc/mpc_fixture.h"

namespace crazysim::rt::mpc {
namespace {

using Kind = dsl::TrajectorySpec::Kind;

using testing::hover_at;
using testing::lemniscate;

TEST(MpcSolver, CostGradientMatchesFiniteDifferences) {
  MpcConfig c;
  c.steps = 8;
  c.horizon_s = 1.2;
  MpcSolver solver(c);
  const Trajectory traj = lemniscate();
  const MpcReference ref = make_reference(traj, 5.0, c);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1, 1);
  // A start that violates the soft bounds (too fast, below the floor) so the penalty
  // terms are part of what is checked.
  State x0 = hover_at(0.2, -0.1, 0.05);
  x0[3] = 2.5;
  x0[5] = -1.5;
  x0[7] = 0.1;
  std::vector<double> z(kNu * c.steps);
  for (int k = 0; k < c.steps; ++k) {
    z[kNu * k + 0] = 0.2 * d(rng);
    z[kNu * k + 1] = 0.2 * d(rng);
    z[kNu * k + 2] = 0.1 * d(rng);
    z[kNu * k + 3] = 9.81 + 4 * d(rng);
  }
  std::vector<double> grad(z.size());
  solver.cost(x0, ref, z.data(), grad.data());
  const double eps = 1e-6;
  for (size_t i = 0; i < z.size(); ++i) {
    std::vector<double> zp = z, zm = z;
    zp[i] += eps;
    zm[i] -= eps;
    const double fd =
        (solver.cost(x0, ref, zp.data(), nullptr) - solver.cost(x0, ref, zm.data(), nullptr)) /
        (2 * eps);
    EXPECT_NEAR(grad[i], fd, 1e-5 * (1 + std::abs(fd))) << "z" << i;
  }
}

TEST(MpcSolver, HoverStaysHover) {
  MpcConfig c;
  MpcSolver solver(c);
  dsl::TrajectorySpec s;
  s.kind = Kind::Line;
  s.points_m = {{0, 0, 0}};
  s.offset_m = {0, 0, 1};
  s.duration_s = 1;
  const Trajectory still(s);
  const MpcSolution& sol = solver.solve(hover_at(0, 0, 1), make_reference(still, 0, c), 0.01);
  ASSERT_TRUE(sol.ok);
  EXPECT_NEAR(sol.inputs[0][0], 0, 1e-6);
  EXPECT_NEAR(sol.inputs[0][1], 0, 1e-6);
  EXPECT_NEAR(sol.inputs[0][3], 9.81, 1e-5);
  EXPECT_NEAR(sol.cost, 0, 1e-9);
}

TEST(MpcSolver, InputsStayInsideTheirBoxes) {
  MpcConfig c;
  MpcSolver solver(c);
  const Trajectory traj = lemniscate();
  // Far from the reference: the unconstrained optimum would tilt far more than 15 deg.
  const MpcSolution& sol = solver.solve(hover_at(3, -2, 0.5), make_reference(traj, 0, c), 0.01);
  ASSERT_TRUE(sol.ok);
  const double tmax = c.max_thrust_n / c.mass_kg;
  bool saturated = false;
  for (const Input& u : sol.inputs) {
    EXPECT_LE(std::abs(u[0]), c.max_tilt_rad + 1e-12);
    EXPECT_LE(std::abs(u[1]), c.max_tilt_rad + 1e-12);
    EXPECT_LE(std::abs(u[2]), c.max_yaw_offset_rad + 1e-12);  // reference yaw is 0
    EXPECT_GE(u[3], 0);
    EXPECT_LE(u[3], tmax + 1e-12);
    saturated |= std::abs(u[1]) > c.max_tilt_rad - 1e-6 || std::abs(u[0]) > c.max_tilt_rad - 1e-6;
  }
  EXPECT_TRUE(saturated) << "this start should push the tilt to its bound";
}

TEST(MpcSolver, SpeedBoundIsSoftButActive) {
  // A reference 6 m away: without the speed penalty the plan would exceed 2 m/s.
  dsl::TrajectorySpec s;
  s.kind = Kind::Line;
  s.points_m = {{0, 0, 0}};
  s.offset_m = {6, 0, 1};
  s.duration_s = 1;
  const Trajectory far(s);
  auto peak_speed = [&](double penalty) {
    MpcConfig c;
    c.state_penalty = penalty;
    c.max_evals = 200;
    MpcSolver solver(c);
    const MpcSolution& sol = solver.solve(hover_at(0, 0, 1), make_reference(far, 0, c), 0.01);
    double peak = 0;
    for (const State& x : sol.predicted)
      peak = std::max(peak, x.segment<3>(3).cwiseAbs().maxCoeff());
    return peak;
  };
  const double free = peak_speed(0), bounded = peak_speed(1000);
  EXPECT_GT(free, 2.5);
  EXPECT_LT(bounded, 2.15);  // soft: a little over, far less than without it
  std::printf("peak planned speed: %.3f m/s without the bound, %.3f m/s with it\n", free, bounded);
}

TEST(MpcSolver, SameProblemSameBytes) {
  MpcConfig c;
  const Trajectory traj = lemniscate();
  auto run = [&] {
    MpcSolver solver(c);
    State x = hover_at(0.1, 0, 1);
    std::vector<double> out;
    for (int i = 0; i < 5; ++i) {
      const MpcSolution& sol = solver.solve(x, make_reference(traj, i * 0.01, c), 0.01);
      x = solver.discretization().step(x, sol.inputs[0], nullptr);
      for (int j = 0; j < kNu; ++j) out.push_back(sol.inputs[0][j]);
    }
    return out;
  };
  EXPECT_EQ(run(), run());
}

TEST(MpcSolver, WarmStartHelps) {
  // From the same state and reference, a solve warm-started from the previous plan gets
  // to a lower cost within a small budget than one started cold.
  MpcConfig c;
  c.max_evals = 8;
  const Trajectory traj = lemniscate();
  MpcSolver warm(c);
  State x = hover_at(0, 0, 1);
  for (int i = 0; i < 100; ++i) {
    const MpcSolution& sol = warm.solve(x, make_reference(traj, 10 + i * 0.01, c), 0.01);
    x = warm.discretization().step(x, sol.inputs[0], nullptr);  // moves on by dt (approx.)
  }
  const MpcReference ref = make_reference(traj, 11, c);
  MpcSolver cold(c);
  const double warm_cost = warm.solve(x, ref, 0.01).cost;
  const double cold_cost = cold.solve(x, ref, 0.01).cost;
  EXPECT_LT(warm_cost, cold_cost);
}

}  // namespace
}  // namespace crazysim::rt::mpc
