#include "runtime/world/contact.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt {

namespace {
constexpr double kHubRadiusM = 0.014;  // inside the feet's reach: the floor meets the feet
}  // namespace

std::array<ContactSphere, kContactSpheres> contact_spheres(const Airframe& af) {
  std::array<ContactSphere, kContactSpheres> s;
  s[0].radius_m = kHubRadiusM;
  for (int m = 0; m < 4; ++m) {
    ContactSphere& r = s[m + 1];
    r.center_body_m = motor_position_body(af, m);
    r.center_body_m.z() = af.top_height_m;  // the propeller's plane
    r.radius_m = af.rotor_radius_m;
    r.rotor = true;
  }
  return s;
}

double contact_reach_m(const Airframe& af) {
  double reach = 0;
  for (const ContactSphere& s : contact_spheres(af))
    reach = std::max(reach, s.center_body_m.norm() + s.radius_m);
  return reach;
}

namespace {

// The penalty load of one touching pair on A: `r_a` the contact point from A's centre of
// mass, `n` points from the other surface to A, `depth` the overlap, `v_rel` A's contact
// point velocity relative to the other's.
void add_pair(const ContactParams& p, const Eigen::Vector3d& r_a, const Eigen::Vector3d& n,
              double depth, const Eigen::Vector3d& v_rel, bool rotor, ContactLoads& out) {
  const double vn = v_rel.dot(n);  // negative: closing
  const double fn = std::max(0.0, p.stiffness_Npm * depth - p.damping_Nspm * vn);
  Eigen::Vector3d ft = -p.friction_Nspm * (v_rel - vn * n);
  const double ft_norm = ft.norm();
  const double ft_max = p.friction_coefficient * fn;
  if (ft_norm > ft_max) ft *= ft_max / ft_norm;
  const Eigen::Vector3d f = fn * n + ft;
  out.force_N += f;
  out.torque_Nm += r_a.cross(f);
  out.overlap_m = std::max(out.overlap_m, depth);
  out.closing_mps = std::max(out.closing_mps, -vn);
  out.rotor_struck |= rotor;
  out.touching = true;
}

}  // namespace

void add_drone_contact(const Airframe& a_af, const BodyMotion& a, const Airframe& b_af,
                       const BodyMotion& b, const ContactParams& p, ContactLoads& out) {
  const double reach = contact_reach_m(a_af) + contact_reach_m(b_af);
  if ((a.position_m - b.position_m).squaredNorm() >= reach * reach) return;
  const auto sa = contact_spheres(a_af);
  const auto sb = contact_spheres(b_af);
  std::array<Eigen::Vector3d, kContactSpheres> rb;
  for (int j = 0; j < kContactSpheres; ++j) rb[j] = b.rotation * sb[j].center_body_m;
  for (int i = 0; i < kContactSpheres; ++i) {
    const Eigen::Vector3d ra = a.rotation * sa[i].center_body_m;
    const Eigen::Vector3d pa = a.position_m + ra;
    for (int j = 0; j < kContactSpheres; ++j) {
      const Eigen::Vector3d pb = b.position_m + rb[j];
      const Eigen::Vector3d d = pa - pb;
      const double dist = d.norm();
      const double depth = sa[i].radius_m + sb[j].radius_m - dist;
      if (depth <= 0) continue;
      // Coincident centres: push apart along the line of the bodies (or up).
      Eigen::Vector3d n = dist > 1e-9 ? Eigen::Vector3d(d / dist) : Eigen::Vector3d::UnitZ();
      // Both bodies feel the pair's force at one point, midway in the overlap, so that the
      // friction keeps the angular momentum as the normal force keeps the momentum.
      const Eigen::Vector3d c = pb + n * (sb[j].radius_m - 0.5 * depth);
      const Eigen::Vector3d ca = c - a.position_m, cb = c - b.position_m;
      const Eigen::Vector3d va = a.velocity_mps + a.omega_world_rps.cross(ca);
      const Eigen::Vector3d vb = b.velocity_mps + b.omega_world_rps.cross(cb);
      add_pair(p, ca, n, depth, va - vb, sa[i].rotor, out);
    }
  }
}

void add_shape_contact(const Airframe& af, const BodyMotion& a, const Shape& shape,
                       const ContactParams& p, ContactLoads& out) {
  if (!may_be_within(shape, a.position_m, contact_reach_m(af))) return;
  for (const ContactSphere& s : contact_spheres(af)) {
    const Eigen::Vector3d c = a.position_m + a.rotation * s.center_body_m;
    const SurfaceDistance sd = surface_distance(shape, c);
    const double depth = s.radius_m - sd.distance_m;
    if (depth <= 0) continue;
    const Eigen::Vector3d at = c - a.position_m - sd.normal * sd.distance_m;  // on the surface
    add_pair(p, at, sd.normal, depth, a.velocity_mps + a.omega_world_rps.cross(at), s.rotor, out);
  }
}

bool contact_crashes(const ContactLoads& c, bool rotors_spinning) {
  if (!c.touching) return false;
  return (c.rotor_struck && rotors_spinning) || c.closing_mps > kCrashClosingSpeedMps;
}

}  // namespace crazysim::rt
