#include "runtime/ground/mpc/pose_filter.h"

#include <gtest/gtest.h>

#include <random>

namespace crazysim::rt::mpc {
namespace {

TEST(PoseFilter, EulerAnglesOfAPose) {
  const double r = 0.1, p = -0.2, y = 2.0;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d e = euler_zyx(q);
  EXPECT_NEAR(e[0], r, 1e-12);
  EXPECT_NEAR(e[1], p, 1e-12);
  EXPECT_NEAR(e[2], y, 1e-12);
}

TEST(PoseFilter, VelocityFromNoisyPositions) {
  // A drone on a circle of 1 m at 0.75 rad/s, seen at 100 Hz with 0.5 mm noise.
  PoseFilter f(PoseFilterConfig{});
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.5e-3);
  double worst = 0, sum2 = 0;
  int n = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.01, w = 0.75;
    const Eigen::Vector3d p(std::cos(w * t), std::sin(w * t), 1);
    const Eigen::Vector3d v(-w * std::sin(w * t), w * std::cos(w * t), 0);
    f.add_pose(t, p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
               Eigen::Quaterniond::Identity());
    if (t > 0.5) {
      const double e = (f.velocity_mps() - v).norm();
      worst = std::max(worst, e);
      sum2 += e * e;
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(sum2 / n), 0.04);  // m/s; a plain finite difference is about 0.1
  EXPECT_LT(worst, 0.1);
  EXPECT_TRUE(f.ready());
}

TEST(PoseFilter, ExtrapolatesToTheSolveTime) {
  PoseFilter f(PoseFilterConfig{});
  for (int i = 0; i <= 200; ++i)
    f.add_pose(i * 0.01, Eigen::Vector3d(0.5 * i * 0.01, 0, 1), Eigen::Quaterniond::Identity());
  const State x = f.state_at(2.0 + 0.004);
  EXPECT_NEAR(x[3], 0.5, 1e-3);
  EXPECT_NEAR(x[0], 1.0 + 0.002, 1e-4);
  // Out-of-order poses are ignored.
  f.add_pose(1.0, Eigen::Vector3d(9, 9, 9), Eigen::Quaterniond::Identity());
  EXPECT_NEAR(f.position_m().x(), 1.0, 1e-3);
}

}  // namespace
}  // namespace crazysim::rt::mpc
