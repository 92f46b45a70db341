#include "runtime/world/drone_dynamics.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt {

Eigen::Vector3d motor_position_body(const Airframe& af, int motor) {
  const double d = af.arm_m * std::sqrt(0.5);
  return {kMotorQuadrant[motor][0] * d, kMotorQuadrant[motor][1] * d, 0.0};
}

void step_motors(const Airframe& af, const std::array<double, 4>& motor_v,
                 const std::array<double, 4>& share, double dt_s, MotorState& motors) {
  // Exact response of a first-order lag over one step with a constant command, and its
  // exact mean over the step (so that the loads are not a half step ahead of the lag).
  const double a_up = 1 - std::exp(-dt_s / af.motor_tau_up_s);
  const double a_down = 1 - std::exp(-dt_s / af.motor_tau_down_s);
  const double m_up = 1 - a_up * af.motor_tau_up_s / dt_s;
  const double m_down = 1 - a_down * af.motor_tau_down_s / dt_s;
  for (int i = 0; i < 4; ++i) {
    const double target = share[i] * af.thrust.thrust_N(motor_v[i]);
    double& t = motors.thrust_N[i];
    const bool up = target > t;
    motors.mean_thrust_N[i] = t + (target - t) * (up ? m_up : m_down);
    t += (target - t) * (up ? a_up : a_down);
  }
}

double ground_effect_factor(double height_m, double rotor_radius_m) {
  if (height_m > 10 * rotor_radius_m) return 1;
  const double h = std::max(height_m, 0.5 * rotor_radius_m);
  const double r = rotor_radius_m / (4 * h);
  return 1 / (1 - r * r);
}

namespace {

// Contact points in the body frame: four feet under the motors and four points on the
// top of the frame, so that a drone can rest, land, tip over and lie upside down.
constexpr int kContactPoints = 8;

Eigen::Vector3d contact_point_body(const Airframe& af, int i) {
  Eigen::Vector3d p = motor_position_body(af, i % 4);
  p.z() = i < 4 ? -af.foot_depth_m : af.top_height_m;
  return p;
}

// Damped penalty force of a point `depth_m` inside a surface with outward normal `n`,
// moving at `v`, with viscous friction bounded by the Coulomb limit. Pushes only.
Eigen::Vector3d penalty_force(const GroundContact& c, double depth_m, const Eigen::Vector3d& n,
                              const Eigen::Vector3d& v) {
  const double vn = v.dot(n);
  const double fn = std::max(0.0, c.stiffness_Npm * depth_m - c.damping_Nspm * vn);
  Eigen::Vector3d ft = -c.friction_Nspm * (v - vn * n);
  const double ft_norm = ft.norm();
  const double ft_max = c.friction_coefficient * fn;
  if (ft_norm > ft_max) ft *= ft_max / ft_norm;
  return fn * n + ft;
}

}  // namespace

BodyLoads compute_loads(const Airframe& af, const Environment& env, const GroundContact& contact,
                        const BodyKinematics& k, const MotorState& motors, const AirAtDrone& air,
                        bool was_on_ground) {
  BodyLoads out;
  const Eigen::Matrix3d R = k.attitude.toRotationMatrix();  // body to world

  // Rotors: thrust along body z at each motor; reaction torque of the spin direction
  // (a counter-clockwise rotor pushes the body clockwise). Near the floor a rotor pushes
  // more for the same power (ground effect).
  Eigen::Vector3d f_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_body = Eigen::Vector3d::Zero();
  double rotor_speed_sum = 0;
  const bool near_floor = env.ground && env.ground_effect && k.position_m.z() < 0.3;
  for (int i = 0; i < 4; ++i) {
    double t = motors.mean_thrust_N[i];
    const Eigen::Vector3d r = motor_position_body(af, i);
    rotor_speed_sum += std::sqrt(t / af.motor_constant_Ns2);
    if (near_floor && R(2, 2) > 0.5) {
      const double h = (k.position_m + R * r).z();
      t *= ground_effect_factor(h / R(2, 2), af.rotor_radius_m);
    }
    f_body.z() += t;
    tau_body.x() += r.y() * t;
    tau_body.y() -= r.x() * t;
    tau_body.z() -= kMotorSpin[i] * af.thrust.thrust2torque_m * t;
  }

  // Drag against the air: rotor drag (blade flapping, proportional to rotor speed, in the
  // rotor plane) and quadratic body drag.
  const Eigen::Vector3d v_air_body = R.transpose() * (k.velocity_mps - air.wind_mps);
  f_body.x() -= af.rotor_drag_Nspm * rotor_speed_sum * v_air_body.x();
  f_body.y() -= af.rotor_drag_Nspm * rotor_speed_sum * v_air_body.y();
  const double q = 0.5 * env.air_density_kgpm3;
  f_body.x() -= q * af.body_drag_xy_m2 * std::abs(v_air_body.x()) * v_air_body.x();
  f_body.y() -= q * af.body_drag_xy_m2 * std::abs(v_air_body.y()) * v_air_body.y();
  f_body.z() -= q * af.body_drag_z_m2 * std::abs(v_air_body.z()) * v_air_body.z();

  Eigen::Vector3d f_world = R * f_body + air.downwash_force_N;
  Eigen::Vector3d tau_world = R * tau_body;

  // Floor and obstacles: damped penalty forces at the contact points.
  const double reach = af.arm_m + af.foot_depth_m;
  const bool floor_near = env.ground && k.position_m.z() < reach;
  bool shapes_near = false;
  for (const Shape& s : env.obstacles) shapes_near |= may_be_within(s, k.position_m, reach);
  if (floor_near || shapes_near) {
    for (int i = 0; i < kContactPoints; ++i) {
      const Eigen::Vector3d r = R * contact_point_body(af, i);
      const Eigen::Vector3d p = k.position_m + r;
      const Eigen::Vector3d v = k.velocity_mps + k.omega_world_rps.cross(r);
      double depth = -p.z();
      Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
      bool touching = floor_near && depth > 0;
      if (!touching && shapes_near) {
        for (const Shape& s : env.obstacles) {
          const SurfaceDistance sd = surface_distance(s, p);
          if (sd.distance_m < 0) {
            depth = -sd.distance_m;
            n = sd.normal;
            touching = true;
            break;
          }
        }
      }
      if (!touching) continue;
      const Eigen::Vector3d f = penalty_force(contact, depth, n, v);
      f_world += f;
      tau_world += r.cross(f);
      out.on_ground = true;
      if (!was_on_ground) out.impact_speed_mps = std::max(out.impact_speed_mps, -v.dot(n));
    }
  }

  out.specific_force_body_mps2 = R.transpose() * f_world / af.mass_kg;
  f_world.z() -= af.mass_kg * env.gravity_mps2;
  out.force_world_N = f_world;
  out.torque_world_Nm = tau_world;
  return out;
}

}  // namespace crazysim::rt
