// The Multi-ranger against the world's geometry: each sensor's range along its body axis,
// its field of view, its rate and its out-of-range reading.
#include "runtime/sensors/multiranger.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::rt {
namespace {

constexpr double kPi = 3.14159265358979323846;

DroneTruth at(double x, double y, double z, double yaw_rad = 0) {
  DroneTruth t;
  t.position_m = {x, y, z};
  t.attitude = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  return t;
}

Geometry room(double x, double y, double z) {
  Geometry g;
  g.shapes = {Shape::room({-x / 2, -y / 2, 0}, {x / 2, y / 2, z})};
  return g;
}

TEST(Multiranger, EachSensorReadsItsWallAlongItsBodyAxis) {
  Multiranger mr(false, 1, 0);
  fw::SensorInput in;
  mr.sample(0, at(0.5, 0.5, 1), room(6, 4, 3), in);
  ASSERT_TRUE(in.ranges_fresh);
  // front (+x), back (-x), left (+y), right (-y), up (+z)
  EXPECT_NEAR(in.ranges_m[0], 2.5, 1e-6);
  EXPECT_NEAR(in.ranges_m[1], 3.5, 1e-6);
  EXPECT_NEAR(in.ranges_m[2], 1.5, 1e-6);
  EXPECT_NEAR(in.ranges_m[3], 2.5, 1e-6);
  EXPECT_NEAR(in.ranges_m[4], 2.0, 1e-6);
  // Turned 90 deg left, the front sensor looks along +y.
  mr.sample(100, at(0.5, 0.5, 1, kPi / 2), room(6, 4, 3), in);
  EXPECT_NEAR(in.ranges_m[0], 1.5, 1e-6);
  EXPECT_NEAR(in.ranges_m[2], 3.5, 1e-6);
}

TEST(Multiranger, TenRoundsASecondAndInfinityOutOfRange) {
  Multiranger mr(false, 1, 0);
  fw::SensorInput in;
  mr.sample(150, at(0, 0, 1), room(6, 4, 3), in);
  EXPECT_FALSE(in.ranges_fresh);
  mr.sample(200, at(0, 0, 1), room(10, 10, 3), in);
  ASSERT_TRUE(in.ranges_fresh);
  EXPECT_TRUE(std::isinf(in.ranges_m[0]));  // 5 m: beyond the 4 m range
  EXPECT_NEAR(in.ranges_m[4], 2.0, 1e-6);
  Geometry nothing;  // no walls: the horizontal sensors see nothing
  mr.sample(300, at(0, 0, 1), nothing, in);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(std::isinf(in.ranges_m[i])) << i;
}

TEST(Multiranger, TheFieldOfViewSeesAnObliqueWallSooner) {
  const Geometry g = room(6, 20, 3);  // the wall ahead at x = 3 m
  const DroneTruth turned = at(0, 0, 1, 30 * kPi / 180);
  const double axis_only = 3 / std::cos(30 * kPi / 180);
  const double in_view = Multiranger::range_in_view(turned, Eigen::Vector3d::UnitX(), g, 0.2356);
  // The edge ray nearest the wall's normal: 30 - 13.5 = 16.5 deg off it.
  EXPECT_NEAR(in_view, 3 / std::cos(16.5 * kPi / 180), 1e-3);
  EXPECT_LT(in_view, axis_only);
  // A post in front is nearer than the wall.
  Geometry post = g;
  post.shapes.push_back(Shape::cylinder({1, 0, 0}, 0.1, 2));
  EXPECT_NEAR(Multiranger::range_in_view(at(0, 0, 1), Eigen::Vector3d::UnitX(), post, 0.2356), 0.9,
              1e-9);
}

TEST(Multiranger, NoiseFollowsTheSeed) {
  Multiranger a(true, 7, 0), b(true, 7, 0), c(true, 8, 0);
  fw::SensorInput ia, ib, ic;
  a.sample(0, at(0, 0, 1), room(6, 4, 3), ia);
  b.sample(0, at(0, 0, 1), room(6, 4, 3), ib);
  c.sample(0, at(0, 0, 1), room(6, 4, 3), ic);
  EXPECT_EQ(ia.ranges_m[0], ib.ranges_m[0]);
  EXPECT_NE(ia.ranges_m[0], ic.ranges_m[0]);
  EXPECT_NEAR(ia.ranges_m[0], 3.0, 0.1);  // 2 mm + 0.5 % of 3 m: 17 mm std dev
}

}  // namespace
}  // namespace crazysim::rt
