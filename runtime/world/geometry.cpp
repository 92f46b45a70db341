#include "runtime/world/geometry.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SurfaceDistance box_distance(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                             const Eigen::Vector3d& p) {
  SurfaceDistance out;
  const Eigen::Vector3d q = p.cwiseMax(lo).cwiseMin(hi);
  const Eigen::Vector3d gap = p - q;
  const double d = gap.norm();
  if (d > 0) {
    out.distance_m = d;
    out.normal = gap / d;
    return out;
  }
  // Inside (or on the surface): out through the nearest face.
  double depth = kInf;
  for (int a = 0; a < 3; ++a) {
    const double below = p[a] - lo[a], above = hi[a] - p[a];
    if (below < depth) depth = below, out.normal = -Eigen::Vector3d::Unit(a);
    if (above < depth) depth = above, out.normal = Eigen::Vector3d::Unit(a);
  }
  out.distance_m = -depth;
  return out;
}

SurfaceDistance cylinder_distance(const Shape& s, const Eigen::Vector3d& p) {
  SurfaceDistance out;
  const Eigen::Vector2d radial = p.head<2>() - s.axis_xy_m;
  const double r = radial.norm();
  const Eigen::Vector2d u = r > 0 ? Eigen::Vector2d(radial / r) : Eigen::Vector2d::UnitX();
  const double z0 = s.min_m.z(), z1 = s.max_m.z();
  const double out_r = r - s.radius_m;                    // > 0 beyond the side
  const double out_z = std::max(z0 - p.z(), p.z() - z1);  // > 0 above or below
  if (out_r > 0 || out_z > 0) {
    Eigen::Vector3d q;
    q.head<2>() = s.axis_xy_m + u * std::min(r, s.radius_m);
    q.z() = std::clamp(p.z(), z0, z1);
    const Eigen::Vector3d gap = p - q;
    out.distance_m = gap.norm();
    out.normal = gap / out.distance_m;
    return out;
  }
  // Inside: the side or a cap, whichever is nearer.
  const double to_side = s.radius_m - r, to_top = z1 - p.z(), to_bottom = p.z() - z0;
  out.distance_m = -to_side;
  out.normal << u, 0;
  if (to_top < -out.distance_m) out.distance_m = -to_top, out.normal = Eigen::Vector3d::UnitZ();
  if (to_bottom < -out.distance_m)
    out.distance_m = -to_bottom, out.normal = -Eigen::Vector3d::UnitZ();
  return out;
}

// The room: free space is its interior; its solid is everything beyond the four walls and
// above the ceiling (below the floor is the ground's business, not the room's).
SurfaceDistance room_distance(const Shape& s, const Eigen::Vector3d& p) {
  SurfaceDistance out;
  Eigen::Vector3d beyond;  // how far past each wall, toward it
  beyond.x() = p.x() < s.min_m.x() ? p.x() - s.min_m.x() : std::max(0.0, p.x() - s.max_m.x());
  beyond.y() = p.y() < s.min_m.y() ? p.y() - s.min_m.y() : std::max(0.0, p.y() - s.max_m.y());
  beyond.z() = std::max(0.0, p.z() - s.max_m.z());
  const double d = beyond.norm();
  if (d > 0) {
    out.distance_m = -d;
    out.normal = -beyond / d;
    return out;
  }
  const double faces[5] = {p.x() - s.min_m.x(), s.max_m.x() - p.x(), p.y() - s.min_m.y(),
                           s.max_m.y() - p.y(), s.max_m.z() - p.z()};
  const Eigen::Vector3d normals[5] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                      Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                      -Eigen::Vector3d::UnitZ()};
  for (int f = 0; f < 5; ++f)
    if (faces[f] < out.distance_m) out.distance_m = faces[f], out.normal = normals[f];
  return out;
}

// Slabs: the entry distance of a ray into the box, +inf if it misses; 0 from inside.
double box_ray(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& o,
               const Eigen::Vector3d& dir) {
  double t0 = 0, t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return kInf;
      continue;
    }
    double near = (lo[a] - o[a]) / dir[a], far = (hi[a] - o[a]) / dir[a];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return kInf;
  }
  return t0;
}

double cylinder_ray(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& dir) {
  if (cylinder_distance(s, o).distance_m <= 0) return 0;
  const double z0 = s.min_m.z(), z1 = s.max_m.z();
  double best = kInf;
  // The side: |o_xy + t d_xy - c|^2 = R^2, the entering root, within the caps' heights.
  const Eigen::Vector2d m = o.head<2>() - s.axis_xy_m;
  const Eigen::Vector2d d = dir.head<2>();
  const double a = d.squaredNorm();
  if (a > 0) {
    const double b = m.dot(d), c = m.squaredNorm() - s.radius_m * s.radius_m;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double t = (-b - std::sqrt(disc)) / a;
      const double z = o.z() + t * dir.z();
      if (t >= 0 && z >= z0 && z <= z1) best = t;
    }
  }
  // The caps, from above or below.
  if (dir.z() != 0) {
    for (double zc : {z0, z1}) {
      const double t = (zc - o.z()) / dir.z();
      if (t < 0 || t >= best) continue;
      if ((m + t * d).squaredNorm() <= s.radius_m * s.radius_m) best = t;
    }
  }
  return best;
}

double room_ray(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& dir) {
  if (room_distance(s, o).distance_m < 0) return 0;
  double best = kInf;
  for (int a = 0; a < 2; ++a) {
    if (dir[a] > 0) best = std::min(best, (s.max_m[a] - o[a]) / dir[a]);
    if (dir[a] < 0) best = std::min(best, (s.min_m[a] - o[a]) / dir[a]);
  }
  if (dir.z() > 0) best = std::min(best, (s.max_m.z() - o.z()) / dir.z());
  return best;
}

}  // namespace

Shape Shape::box(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m) {
  Shape s;
  s.kind = Kind::Box;
  s.min_m = a_m.cwiseMin(b_m);
  s.max_m = a_m.cwiseMax(b_m);
  return s;
}

Shape Shape::cylinder(const Eigen::Vector3d& base_center_m, double radius_m, double height_m) {
  Shape s;
  s.kind = Kind::Cylinder;
  s.axis_xy_m = base_center_m.head<2>();
  s.radius_m = radius_m;
  s.min_m = base_center_m - Eigen::Vector3d(radius_m, radius_m, 0);
  s.max_m = base_center_m + Eigen::Vector3d(radius_m, radius_m, height_m);
  return s;
}

Shape Shape::room(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m) {
  Shape s = box(a_m, b_m);
  s.kind = Kind::Room;
  return s;
}

SurfaceDistance surface_distance(const Shape& s, const Eigen::Vector3d& p_m) {
  switch (s.kind) {
    case Shape::Kind::Box:
      return box_distance(s.min_m, s.max_m, p_m);
    case Shape::Kind::Cylinder:
      return cylinder_distance(s, p_m);
    case Shape::Kind::Room:
      return room_distance(s, p_m);
  }
  return {};
}

double ray_cast(const Shape& s, const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir) {
  switch (s.kind) {
    case Shape::Kind::Box:
      return box_ray(s.min_m, s.max_m, origin_m, dir);
    case Shape::Kind::Cylinder:
      return cylinder_ray(s, origin_m, dir);
    case Shape::Kind::Room:
      return room_ray(s, origin_m, dir);
  }
  return kInf;
}

bool may_be_within(const Shape& s, const Eigen::Vector3d& p_m, double reach_m) {
  if (s.kind == Shape::Kind::Room)
    return p_m.x() < s.min_m.x() + reach_m || p_m.x() > s.max_m.x() - reach_m ||
           p_m.y() < s.min_m.y() + reach_m || p_m.y() > s.max_m.y() - reach_m ||
           p_m.z() > s.max_m.z() - reach_m;
  return (p_m.array() > s.min_m.array() - reach_m).all() &&
         (p_m.array() < s.max_m.array() + reach_m).all();
}

std::string shape_label(const std::vector<Shape>& shapes, std::size_t index) {
  if (shapes[index].kind == Shape::Kind::Room) return "the room";
  std::size_t n = 0;
  for (std::size_t i = 0; i <= index; ++i) n += shapes[i].kind != Shape::Kind::Room;
  return "obstacle " + std::to_string(n);
}

std::string shape_label(const std::vector<Shape>& shapes, std::size_t index,
                        const Eigen::Vector3d& near_m) {
  if (shapes[index].kind != Shape::Kind::Room) return shape_label(shapes, index);
  return surface_distance(shapes[index], near_m).normal.z() < -0.5 ? "the room's ceiling"
                                                                   : "the room's wall";
}

double Geometry::clearance_m(const Eigen::Vector3d& p_m, int* nearest) const {
  double best = kInf;
  int which = -1;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const double d = surface_distance(shapes[i], p_m).distance_m;
    if (d < best) best = d, which = static_cast<int>(i);
  }
  if (nearest) *nearest = which;
  return best;
}

double Geometry::ray_cast_m(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                            bool with_floor) const {
  double best = kInf;
  if (floor && with_floor && dir.z() < 0) best = std::max(0.0, origin_m.z()) / -dir.z();
  for (const Shape& s : shapes) best = std::min(best, ray_cast(s, origin_m, dir));
  return best;
}

}  // namespace crazysim::rt
