// The world's static geometry: solid boxes and vertical cylinders (obstacles), and a room
// (its four walls and its ceiling; its floor is the world's ground at z = 0). One meaning
// of "where is the nearest surface" serves the contacts (runtime/world/contact.h and the
// feet of drone_dynamics.h), the range sensors (ray casts) and the `clearance` signal, so
// that what a drone strikes, what its sensors see and what an expectation measures are the
// same surfaces. Plain Eigen; world frame, SI units.
//
// Signed distance: positive in free space (outside a solid, inside the room), negative
// inside a solid or beyond the room's walls (at any height) or ceiling; its magnitude is the
// Euclidean distance to the nearest surface point, and `normal` is the unit vector from that point
// into free space. A ray cast returns the distance along a unit direction to the first surface it
// meets (0 when it starts inside a solid), +inf when it meets none.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

namespace crazysim::rt {

struct Shape {
  enum class Kind { Box, Cylinder, Room } kind = Kind::Box;
  // Box and Room: the axis-aligned extent (a room's interior; its min z is the floor).
  // Cylinder: the bounding box; its axis is vertical through `axis_xy_m`, from min z to
  // max z, with `radius_m`.
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
  Eigen::Vector2d axis_xy_m = Eigen::Vector2d::Zero();
  double radius_m = 0;

  static Shape box(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m);  // any two corners
  static Shape cylinder(const Eigen::Vector3d& base_center_m, double radius_m, double height_m);
  static Shape room(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m);
};

struct SurfaceDistance {
  double distance_m = std::numeric_limits<double>::infinity();  // signed, see above
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();            // into free space
};

// The signed distance from `p_m` to the shape's surface.
SurfaceDistance surface_distance(const Shape& s, const Eigen::Vector3d& p_m);

// Distance along the unit direction `dir` from `origin_m` to the shape's surface; +inf
// when the ray meets none, 0 when it starts inside a solid (or beyond a room's walls).
double ray_cast(const Shape& s, const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir);

// Whether `p_m` may be within `reach_m` of the shape's surface (a cheap broad phase: never
// false where the distance is below `reach_m`).
bool may_be_within(const Shape& s, const Eigen::Vector3d& p_m, double reach_m);

// How a shape is named in events and reports: "obstacle 2", "the room"; with the point that
// touched it, the room's part: "the room's ceiling", "the room's wall".
std::string shape_label(const std::vector<Shape>& shapes, std::size_t index);
std::string shape_label(const std::vector<Shape>& shapes, std::size_t index,
                        const Eigen::Vector3d& near_m);

// Every shape of the world and the floor.
struct Geometry {
  std::vector<Shape> shapes;
  bool floor = true;  // the ground at z = 0

  // The smallest signed distance from `p_m` to a shape (the floor not counted); +inf with
  // no shapes. `nearest` (if given) gets the index of that shape, or -1.
  double clearance_m(const Eigen::Vector3d& p_m, int* nearest = nullptr) const;
  // The first surface along the ray, the floor included (seen from above only) unless
  // `with_floor` is false.
  double ray_cast_m(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                    bool with_floor = true) const;
  bool empty() const { return shapes.empty(); }
};

}  // namespace crazysim::rt
