#include "runtime/world/drone_dynamics.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt {

Eigen::Vector3d motor_position_body(const Airframe& af, int motor) {
  const double d = af.arm_m * std::sqrt(0.5);
  return {kMotorQuadrant[motor][0] * d, kMotorQuadrant[motor][1] * d, 0.0};
}

void step_motors(const Airframe& af, const std::array<double, 4>& motor_v, double dt_s,
                 MotorState& motors) {
  // Exact response of a first-order lag over one step with a constant command.
  const double a_up = 1 - std::exp(-dt_s / af.motor_tau_up_s);
  const double a_down = 1 - std::exp(-dt_s / af.motor_tau_down_s);
  for (int i = 0; i < 4; ++i) {
    const double target = af.thrust.thrust_N(motor_v[i]);
    double& t = motors.thrust_N[i];
    t += (target - t) * (target > t ? a_up : a_down);
  }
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

}  // namespace

BodyLoads compute_loads(const Airframe& af, const Environment& env, const GroundContact& contact,
                        const BodyKinematics& k, const MotorState& motors, const AirAtDrone& air,
                        bool was_on_ground) {
  BodyLoads out;
  const Eigen::Matrix3d R = k.attitude.toRotationMatrix();  // body to world

  // Rotors: thrust along body z at each motor; reaction torque of the spin direction
  // (a counter-clockwise rotor pushes the body clockwise).
  Eigen::Vector3d f_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_body = Eigen::Vector3d::Zero();
  double rotor_speed_sum = 0;
  for (int i = 0; i < 4; ++i) {
    const double t = motors.thrust_N[i];
    const Eigen::Vector3d r = motor_position_body(af, i);
    f_body.z() += t;
    tau_body.x() += r.y() * t;
    tau_body.y() -= r.x() * t;
    tau_body.z() -= kMotorSpin[i] * af.thrust.thrust2torque_m * t;
    rotor_speed_sum += std::sqrt(t / af.motor_constant_Ns2);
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

  Eigen::Vector3d f_world = R * f_body;
  Eigen::Vector3d tau_world = R * tau_body;

  // Ground: damped penalty forces at the contact points, pushing only.
  if (env.ground && k.position_m.z() < af.arm_m + af.foot_depth_m) {
    for (int i = 0; i < kContactPoints; ++i) {
      const Eigen::Vector3d r = R * contact_point_body(af, i);
      const double depth = -(k.position_m.z() + r.z());
      if (depth <= 0) continue;
      const Eigen::Vector3d v = k.velocity_mps + k.omega_world_rps.cross(r);
      double fn = contact.stiffness_Npm * depth - contact.damping_Nspm * v.z();
      if (fn < 0) fn = 0;
      Eigen::Vector3d f(-contact.friction_Nspm * v.x(), -contact.friction_Nspm * v.y(), fn);
      const double ft = std::hypot(f.x(), f.y());
      const double ft_max = contact.friction_coefficient * fn;
      if (ft > ft_max) {
        const double s = ft > 0 ? ft_max / ft : 0;
        f.x() *= s;
        f.y() *= s;
      }
      f_world += f;
      tau_world += r.cross(f);
      out.on_ground = true;
      if (!was_on_ground) out.impact_speed_mps = std::max(out.impact_speed_mps, -v.z());
    }
  }

  out.specific_force_body_mps2 = R.transpose() * f_world / af.mass_kg;
  f_world.z() -= af.mass_kg * env.gravity_mps2;
  out.force_world_N = f_world;
  out.torque_world_Nm = tau_world;
  return out;
}

}  // namespace crazysim::rt
