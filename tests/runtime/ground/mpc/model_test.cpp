#include "runtime/ground/mpc/model.h"

#include <gtest/gtest.h>

#include <random>

namespace crazysim::rt::mpc {
namespace {

State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1, 1);
  State x;
  for (int i = 0; i < kNx; ++i) x[i] = d(rng);
  x.segment<3>(6) *= 0.3;  // attitudes within about 17 deg
  return x;
}

Input random_input(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1, 1);
  Input u;
  u << 0.25 * d(rng), 0.25 * d(rng), 0.2 * d(rng), 9.81 + 3 * d(rng);
  return u;
}

TEST(MpcModel, HoverIsAnEquilibrium) {
  ModelConfig m;
  State x = State::Zero();
  x[2] = 1;
  Input u(0, 0, 0, m.gravity_mps2);
  EXPECT_LT(dynamics(m, x, u).norm(), 1e-12);
  const Discretization d(m, 0.15, 1);
  EXPECT_LT((d.step(x, u, nullptr) - x).norm(), 1e-12);
}

TEST(MpcModel, SignsOfTheEquations) {
  // Positive pitch tilts the thrust to +x, positive roll to -y (eq. 1 at yaw 0).
  ModelConfig m;
  State x = State::Zero();
  x[7] = 0.1;
  const Input u(0, 0.1, 0, 10);
  State f = dynamics(m, x, u);
  EXPECT_NEAR(f[3], 10 * std::sin(0.1), 1e-12);
  x[7] = 0;
  x[6] = 0.1;
  f = dynamics(m, x, Input(0.1, 0, 0, 10));
  EXPECT_NEAR(f[4], -10 * std::sin(0.1), 1e-12);
  // The attitude relaxes to its command with time constant tau.
  x.setZero();
  f = dynamics(m, x, Input(0.2, 0, 0, 9.81));
  EXPECT_NEAR(f[6], 0.2 / 0.08, 1e-12);
}

TEST(MpcModel, DiscreteStepMatchesFineIntegration) {
  std::mt19937 rng(1);
  ModelConfig m;
  for (int substeps : {1, 2}) {
    const Discretization d(m, 0.15, substeps);
    double worst = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const State x = random_state(rng);
      const Input u = random_input(rng);
      worst = std::max(
          worst,
          (d.step(x, u, nullptr) - integrate_rk4(m, x, u, 0.15, 2000)).cwiseAbs().maxCoeff());
    }
    // Attitude exact; p and v within millimetres over a 0.15 s step with attitude jumps of
    // up to 0.5 rad, and fourth order in the sub-interval (about 11x better for 2).
    EXPECT_LT(worst, substeps == 1 ? 5e-3 : 5e-4) << substeps;
  }
}

TEST(MpcModel, AdjointMatchesFiniteDifferences) {
  std::mt19937 rng(2);
  ModelConfig m;
  m.tau_pitch_s = 0.07;
  m.tau_yaw_s = 0.11;
  const Discretization d(m, 0.15, 2);
  for (int trial = 0; trial < 20; ++trial) {
    const State x = random_state(rng);
    const Input u = random_input(rng);
    State lambda = random_state(rng);
    Discretization::Tape tape;
    d.step(x, u, &tape);
    State dx;
    Input du;
    d.backward(x, u, tape, lambda, &dx, &du);
    const double eps = 1e-6;
    for (int i = 0; i < kNx; ++i) {
      State xp = x, xm = x;
      xp[i] += eps;
      xm[i] -= eps;
      const double fd = lambda.dot(d.step(xp, u, nullptr) - d.step(xm, u, nullptr)) / (2 * eps);
      EXPECT_NEAR(dx[i], fd, 1e-6 * (1 + std::abs(fd))) << "x" << i;
    }
    for (int i = 0; i < kNu; ++i) {
      Input up = u, um = u;
      up[i] += eps;
      um[i] -= eps;
      const double fd = lambda.dot(d.step(x, up, nullptr) - d.step(x, um, nullptr)) / (2 * eps);
      EXPECT_NEAR(du[i], fd, 1e-6 * (1 + std::abs(fd))) << "u" << i;
    }
  }
}

TEST(MpcModel, ThrustAxisJacobianMatchesFiniteDifferences) {
  const double r = 0.2, p = -0.3, y = 1.1, eps = 1e-7;
  const Eigen::Matrix3d J = thrust_axis_jacobian(r, p, y);
  const Eigen::Vector3d fd0 = (thrust_axis(r + eps, p, y) - thrust_axis(r - eps, p, y)) / (2 * eps);
  const Eigen::Vector3d fd1 = (thrust_axis(r, p + eps, y) - thrust_axis(r, p - eps, y)) / (2 * eps);
  const Eigen::Vector3d fd2 = (thrust_axis(r, p, y + eps) - thrust_axis(r, p, y - eps)) / (2 * eps);
  EXPECT_LT((J.col(0) - fd0).norm(), 1e-8);
  EXPECT_LT((J.col(1) - fd1).norm(), 1e-8);
  EXPECT_LT((J.col(2) - fd2).norm(), 1e-8);
  EXPECT_NEAR(thrust_axis(r, p, y).norm(), 1, 1e-12);
}

}  // namespace
}  // namespace crazysim::rt::mpc
