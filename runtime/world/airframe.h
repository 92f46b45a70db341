// Physical presets of the Crazyflie 2.1 variants: mass, inertia, rotor geometry and the
// firmware's own thrust(V) tables (firmware/platform/props.h). Read-only data, SI units.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

#include "dsl/scenario.h"
#include "firmware/platform/props.h"

namespace crazysim::rt {

// The firmware's battery-compensation table for one propeller set:
// thrust per motor (N) = c0 + c1 V + c2 V^2 + c3 V^3 with V the motor voltage.
struct ThrustCurve {
  double c0_N, c1_NpV, c2_NpV2, c3_NpV3;
  double thrust_min_N;     // THRUST_MIN of the firmware
  double thrust_max_N;     // THRUST_MAX of the firmware (per motor)
  double thrust2torque_m;  // yaw torque per newton of thrust

  double thrust_N(double motor_v) const {
    const double t = c0_N + motor_v * (c1_NpV + motor_v * (c2_NpV2 + motor_v * c3_NpV3));
    return t > 0 ? t : 0;
  }
};

// The drone models a scenario names (`model cf21 | cf21_legacy | cf21_upgrade`): the
// scenario's enum, whose words are in dsl::drone_model_names().
using DroneModel = dsl::DroneModel;

// Everything the physics needs to know about one airframe.
struct Airframe {
  DroneModel model = DroneModel::Cf21;
  fw::Propellers props = fw::Propellers::Cf21Plus;  // the firmware's platform option
  double mass_kg = 0.029;
  Eigen::Vector3d inertia_kgm2{16.571710e-6, 16.655602e-6, 29.261652e-6};
  ThrustCurve thrust{};
  double arm_m = 0.046;             // motor to centre; motors at 45 deg off the x axis
  double motor_tau_up_s = 0.0125;   // first-order lag of the thrust, spinning up
  double motor_tau_down_s = 0.025;  // and spinning down
  // Rotor speed model (for rotor drag and downwash): thrust = k_motor * omega^2.
  double motor_constant_Ns2 = 1.7965e-8;
  double rotor_drag_Nspm = 9.1785e-7;  // per rotor, per (rad/s) of rotor speed, per m/s
  double body_drag_xy_m2 = 0.0012;     // Cd * A sideways
  double body_drag_z_m2 = 0.0030;      // Cd * A vertically
  double rotor_radius_m = 0.0235;      // 2.1+ propellers: 47 mm
  double foot_depth_m = 0.015;         // feet below the centre of mass
  double top_height_m = 0.012;         // top of the frame above the centre of mass
};

// Rotation directions, M1..M4: +1 = counter-clockwise seen from above.
// M1 front-right CCW, M2 back-right CW, M3 back-left CCW, M4 front-left CW.
constexpr std::array<int, 4> kMotorSpin = {+1, -1, +1, -1};
// Motor positions as signs of (x, y): M1 (+,-), M2 (-,-), M3 (-,+), M4 (+,+).
constexpr std::array<std::array<int, 2>, 4> kMotorQuadrant = {
    {{+1, -1}, {-1, -1}, {-1, +1}, {+1, +1}}};

// The one table of drone models: the preset of each (its thrust curve and THRUST_MAX are
// the firmware's own, firmware/platform/props.h).
const Airframe& airframe(DroneModel model);

}  // namespace crazysim::rt
