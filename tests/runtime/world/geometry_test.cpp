// The world's geometry against its stated meaning (runtime/world/geometry.h), checked
// mechanically on random shapes, points and rays: the sign of the distance against an
// independent inside test, the nearest point on the surface, no surface point nearer
// (dense samples of every face), and a ray's hit on the surface with free space before it.
#include "runtime/world/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace crazysim::rt {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rng {
  std::mt19937_64 gen;
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen);
  }
  Eigen::Vector3d in_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return {uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y()), uniform(lo.z(), hi.z())};
  }
  Eigen::Vector3d direction() {
    const double z = uniform(-1, 1), a = uniform(0, 2 * kPi), r = std::sqrt(1 - z * z);
    return {r * std::cos(a), r * std::sin(a), z};
  }
};

Shape random_shape(Rng& rng, Shape::Kind kind) {
  const Eigen::Vector3d a = rng.in_box({-2, -2, 0}, {2, 2, 1});
  const Eigen::Vector3d size = rng.in_box({0.2, 0.2, 0.2}, {2, 2, 2});
  switch (kind) {
    case Shape::Kind::Box:
      return Shape::box(a, a + size);
    case Shape::Kind::Cylinder:
      return Shape::cylinder(a, size.x() / 2, size.z());
    case Shape::Kind::Room:
      return Shape::room({a.x(), a.y(), 0}, Eigen::Vector3d(a.x(), a.y(), 0) + 2 * size);
  }
  return {};
}

// Independent of geometry.cpp: is `p` in the solid part of the shape?
bool in_solid(const Shape& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case Shape::Kind::Box:
      return (p.array() > s.min_m.array()).all() && (p.array() < s.max_m.array()).all();
    case Shape::Kind::Cylinder:
      return (p.head<2>() - s.axis_xy_m).norm() < s.radius_m && p.z() > s.min_m.z() &&
             p.z() < s.max_m.z();
    case Shape::Kind::Room:
      return p.x() < s.min_m.x() || p.x() > s.max_m.x() || p.y() < s.min_m.y() ||
             p.y() > s.max_m.y() || p.z() > s.max_m.z();
  }
  return false;
}

// Points spread over every face of the shape (the room: walls and ceiling, no floor).
std::vector<Eigen::Vector3d> surface_samples(const Shape& s, Rng& rng, int n) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector3d lo = s.min_m, hi = s.max_m;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p = rng.in_box(lo, hi);
    if (s.kind == Shape::Kind::Cylinder) {
      const double a = rng.uniform(0, 2 * kPi);
      const int face = i % 3;
      const double r = face == 0 ? s.radius_m : s.radius_m * std::sqrt(rng.uniform(0, 1));
      p.head<2>() = s.axis_xy_m + r * Eigen::Vector2d(std::cos(a), std::sin(a));
      if (face == 1) p.z() = lo.z();
      if (face == 2) p.z() = hi.z();
    } else {
      const int faces = s.kind == Shape::Kind::Room ? 5 : 6;
      const int face = i % faces;  // x lo, x hi, y lo, y hi, z hi, z lo
      const int axis = face < 4 ? face / 2 : 2;
      p[axis] = (face < 4 ? face % 2 == 1 : face == 4) ? hi[axis] : lo[axis];
    }
    out.push_back(p);
  }
  return out;
}

// Is `q` on the shape's surface (within `tol`)?
bool on_surface(const Shape& s, const Eigen::Vector3d& q, double tol) {
  Eigen::Vector3d lo = s.min_m;
  const Eigen::Vector3d hi = s.max_m;
  if (s.kind == Shape::Kind::Room) lo.z() = -1e300;  // its walls go down past the floor
  const bool within =
      (q.array() >= lo.array() - tol).all() && (q.array() <= hi.array() + tol).all();
  if (!within) return false;
  if (s.kind == Shape::Kind::Cylinder) {
    const double r = (q.head<2>() - s.axis_xy_m).norm();
    return std::abs(r - s.radius_m) < tol ||
           (r <= s.radius_m + tol &&
            (std::abs(q.z() - lo.z()) < tol || std::abs(q.z() - hi.z()) < tol));
  }
  for (int a = 0; a < 3; ++a) {
    if (std::abs(q[a] - hi[a]) < tol) return true;
    if (std::abs(q[a] - lo[a]) < tol && !(s.kind == Shape::Kind::Room && a == 2)) return true;
  }
  return false;
}

class GeometryMeaning : public ::testing::TestWithParam<Shape::Kind> {};

TEST_P(GeometryMeaning, TheSignedDistanceIsTheDistanceToTheNearestSurfacePoint) {
  Rng rng(11 + static_cast<int>(GetParam()));
  for (int trial = 0; trial < 40; ++trial) {
    const Shape s = random_shape(rng, GetParam());
    const std::vector<Eigen::Vector3d> surface = surface_samples(s, rng, 24000);
    for (int k = 0; k < 50; ++k) {
      Eigen::Vector3d p = rng.in_box(s.min_m.array() - 1.0, s.max_m.array() + 1.0);
      if (s.kind == Shape::Kind::Room) p.z() = std::abs(p.z());  // above the floor
      const SurfaceDistance d = surface_distance(s, p);
      ASSERT_NEAR(d.normal.norm(), 1.0, 1e-9);
      if (std::abs(d.distance_m) > 1e-9) {
        ASSERT_EQ(d.distance_m < 0, in_solid(s, p));
      }
      // The nearest point: on the surface, |distance| away, the normal pointing to free space.
      const Eigen::Vector3d q = p - d.distance_m * d.normal;
      ASSERT_TRUE(on_surface(s, q, 1e-9)) << q.transpose();
      ASSERT_FALSE(in_solid(s, q + 1e-6 * d.normal));
      // No surface point nearer; the dense samples come close to it.
      double nearest = 1e300;
      for (const Eigen::Vector3d& x : surface) nearest = std::min(nearest, (x - p).norm());
      ASSERT_GE(nearest, std::abs(d.distance_m) - 1e-9);
      ASSERT_LT(nearest, std::abs(d.distance_m) + 0.06);
    }
  }
}

TEST_P(GeometryMeaning, ARayHitsTheFirstSurfaceWithFreeSpaceBeforeIt) {
  Rng rng(23 + static_cast<int>(GetParam()));
  int hits = 0, misses = 0, inside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Shape s = random_shape(rng, GetParam());
    for (int k = 0; k < 40; ++k) {
      Eigen::Vector3d o = rng.in_box(s.min_m.array() - 1.5, s.max_m.array() + 1.5);
      if (s.kind == Shape::Kind::Room) o.z() = std::abs(o.z());  // above the floor
      const Eigen::Vector3d dir = rng.direction();
      const double t = ray_cast(s, o, dir);
      if (in_solid(s, o)) {
        ASSERT_EQ(t, 0);
        ++inside;
        continue;
      }
      ASSERT_GE(t, 0);
      const double span = std::isfinite(t) ? t : 20.0;
      for (int i = 1; i < 400; ++i)
        ASSERT_FALSE(in_solid(s, o + span * i / 400.0 * dir)) << "a surface before the hit";
      if (std::isfinite(t)) {
        ASSERT_TRUE(on_surface(s, o + t * dir, 1e-9));
        ++hits;
      } else {
        ++misses;
      }
    }
  }
  // Each case happens often enough to mean something.
  EXPECT_GT(hits, 50);
  EXPECT_GT(inside, 20);
  if (GetParam() != Shape::Kind::Room) {
    EXPECT_GT(misses, 200);  // a room encloses every ray
  }
}

TEST_P(GeometryMeaning, TheBroadPhaseNeverMissesAShapeWithinReach) {
  Rng rng(31 + static_cast<int>(GetParam()));
  for (int trial = 0; trial < 40; ++trial) {
    const Shape s = random_shape(rng, GetParam());
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d p = rng.in_box(s.min_m.array() - 0.5, s.max_m.array() + 0.5);
      const double reach = rng.uniform(0, 0.3);
      if (surface_distance(s, p).distance_m < reach) {
        ASSERT_TRUE(may_be_within(s, p, reach));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, GeometryMeaning,
                         ::testing::Values(Shape::Kind::Box, Shape::Kind::Cylinder,
                                           Shape::Kind::Room));

TEST(Geometry, ClearanceIsTheNearestShapeAndIgnoresTheFloor) {
  Geometry g;
  EXPECT_TRUE(std::isinf(g.clearance_m({0, 0, 0.01})));  // the floor is not counted
  g.shapes = {Shape::room({-3, -2, 0}, {3, 2, 3}), Shape::cylinder({1, 0, 0}, 0.2, 1.5)};
  int nearest = -2;
  EXPECT_NEAR(g.clearance_m({0, 0, 1}, &nearest), 0.8, 1e-12);
  EXPECT_EQ(nearest, 1);
  EXPECT_NEAR(g.clearance_m({-2.7, 0, 1}, &nearest), 0.3, 1e-12);
  EXPECT_EQ(nearest, 0);
  EXPECT_NEAR(g.clearance_m({0, 0, 2.9}), 0.1, 1e-12);   // the ceiling
  EXPECT_NEAR(g.clearance_m({1.1, 0, 1}), -0.1, 1e-12);  // inside the cylinder
  EXPECT_EQ(shape_label(g.shapes, 0), "the room");
  EXPECT_EQ(shape_label(g.shapes, 1), "obstacle 1");
  EXPECT_EQ(shape_label(g.shapes, 0, {0, 0, 2.9}), "the room's ceiling");
  EXPECT_EQ(shape_label(g.shapes, 0, {2.9, 0, 1}), "the room's wall");
}

TEST(Geometry, ARayFromAboveSeesTheFloorOrWhatStandsOnIt) {
  Geometry g;
  const Eigen::Vector3d down(0, 0, -1);
  EXPECT_NEAR(g.ray_cast_m({0, 0, 1}, down), 1.0, 1e-12);
  EXPECT_TRUE(std::isinf(g.ray_cast_m({0, 0, 1}, {1, 0, 0})));
  g.shapes = {Shape::box({-0.5, -0.5, 0}, {0.5, 0.5, 0.4}), Shape::room({-3, -2, 0}, {3, 2, 3})};
  EXPECT_NEAR(g.ray_cast_m({0, 0, 1}, down), 0.6, 1e-12);
  EXPECT_NEAR(g.ray_cast_m({0, 0, 1}, {1, 0, 0}), 3.0, 1e-12);
  EXPECT_NEAR(g.ray_cast_m({0, 0, 1}, {0, 0, 1}), 2.0, 1e-12);
  g.floor = false;
  EXPECT_TRUE(std::isinf(g.ray_cast_m({1, 1, 1}, down)));
}

}  // namespace
}  // namespace crazysim::rt
