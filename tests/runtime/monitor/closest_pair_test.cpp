#include "runtime/monitor/closest_pair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace crazysim::rt {
namespace {

PointPair brute_force(const std::vector<Eigen::Vector3d>& p) {
  PointPair best;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (!p[i].allFinite() || !p[j].allFinite()) continue;
      double d = (p[i] - p[j]).norm();
      if (d < best.distance_m) best = {d, static_cast<int>(i), static_cast<int>(j)};
    }
  return best;
}

std::vector<Eigen::Vector3d> grid_fleet(int side, double spacing_m, double z_m = 1) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) p.emplace_back(i * spacing_m, j * spacing_m, z_m);
  return p;
}

TEST(ClosestPair, FewerThanTwoPointsHaveNoPair) {
  ClosestPairFinder f;
  EXPECT_TRUE(std::isinf(f.find({}).distance_m));
  EXPECT_EQ(f.find({Eigen::Vector3d(1, 2, 3)}).a, -1);
  EXPECT_EQ(f.find({Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(NAN, 0, 0)}).a, -1);
}

TEST(ClosestPair, MatchesBruteForceOnRandomLayoutsAcrossCalls) {
  std::mt19937_64 rng(42);
  ClosestPairFinder f;  // one finder: its hint carries over between unrelated layouts
  for (int trial = 0; trial < 200; ++trial) {
    int n = 2 + static_cast<int>(rng() % 200);
    double scale = std::pow(10.0, static_cast<double>(rng() % 6) - 2);  // 1 cm .. 1 km
    std::uniform_real_distribution<double> u(-scale, scale);
    std::vector<Eigen::Vector3d> p;
    for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), trial % 3 == 0 ? 0.0 : u(rng));
    if (trial % 7 == 0) p.push_back(p[rng() % p.size()]);  // an exact collision
    PointPair want = brute_force(p), got = f.find(p);
    ASSERT_DOUBLE_EQ(got.distance_m, want.distance_m) << "trial " << trial;
    EXPECT_EQ(got.a, want.a);
    EXPECT_EQ(got.b, want.b);
  }
}

TEST(ClosestPair, OutliersFarAwayDoNotBreakIt) {
  auto p = grid_fleet(10, 0.5);
  p.emplace_back(1e5, -1e5, 30);
  p[37] += Eigen::Vector3d(0.2, 0.1, 0);
  ClosestPairFinder f;
  PointPair want = brute_force(p), got = f.find(p);
  EXPECT_DOUBLE_EQ(got.distance_m, want.distance_m);
  EXPECT_EQ(got.a, want.a);
  EXPECT_EQ(got.b, want.b);
}

TEST(ClosestPair, CostIsLinearFor1024Drones) {
  ClosestPairFinder f;
  auto p = grid_fleet(32, 0.6);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> jitter(0, 0.02);
  for (auto& q : p) q += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  PointPair first = f.find(p);
  EXPECT_NEAR(first.distance_m, brute_force(p).distance_m, 1e-12);
  // A tick later, with the hint of the previous answer: a few neighbours per drone.
  for (auto& q : p) q += Eigen::Vector3d(jitter(rng), jitter(rng), 0) * 0.01;
  PointPair next = f.find(p);
  EXPECT_NEAR(next.distance_m, brute_force(p).distance_m, 1e-12);
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  EXPECT_LT(f.last_evaluations(), 10 * n) << "brute force would be " << n * (n - 1) / 2;
  // Twice the drones, about twice the cost.
  auto big = grid_fleet(45, 0.6);
  f.find(big);
  EXPECT_NEAR(f.find(big).distance_m, 0.6, 1e-12);
  EXPECT_LT(f.last_evaluations(), 10 * static_cast<std::int64_t>(big.size()));
}

}  // namespace
}  // namespace crazysim::rt
