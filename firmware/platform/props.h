// The propeller/motor tables of the Crazyflie 2.1 (platform options). The firmware
// compensates the battery with the cubic thrust(V_motor); the runtime's motor model
// reads the same table, so that compensation cancels as on the real drone.
#pragma once

namespace crazysim::fw {

enum class Propellers { Cf21Plus, Legacy, ThrustUpgrade };

struct PropTable {
  // Per-motor thrust in N of the motor voltage V: c0 + c1 V + c2 V^2 + c3 V^3.
  double c0, c1, c2, c3;
  double thrust_min_n;     // below this the compensation outputs 0
  double thrust_max_n;     // per-motor thrust that PWM 65535 stands for
  double thrust2torque_m;  // yaw torque per thrust, m
  double mass_kg;          // vehicle mass the table belongs to
  double arm_length_m;     // motor arm (centre to motor), m
};

// The table of a propeller setup.
// The coefficients, THRUST_MIN, THRUST_MAX and THRUST2TORQUE of platform_defaults_cf2.h
// (the battery-compensated build) as the real build reads them: float literals, so
// static_cast<float> of these doubles gives the real firmware's floats exactly
// (tests/firmware/differential/battery_compensation_test.cpp reads them from the vendored
// release).
constexpr PropTable prop_table(Propellers p) {
  switch (p) {
    case Propellers::Legacy:
      return {-0.014830744918356092,
              0.04724465241828281,
              -0.01847364358025878,
              0.005960923942142,
              0.012817578393224994,
              0.12,
              0.007350862856566459,
              0.029,
              0.046};
    case Propellers::ThrustUpgrade:
      return {0.006728127583707208,
              0.01011557616217668,
              0.010263198062061085,
              0.0028358638322392503,
              0.01922636758983749,
              0.18,
              0.0051648627905205285,
              0.0325,
              0.046};
    case Propellers::Cf21Plus:
    default:
      return {-0.02476537915958403,
              0.06523793527519485,
              -0.026792504967750107,
              0.006776789303971145,
              0.012817578393224994,
              0.12,
              0.0069928948992470565,
              0.029,
              0.046};
  }
}

// Thrust (N) of one motor at motor voltage `v` (V), by the table's cubic.
constexpr double motor_thrust_n(const PropTable& t, double v) {
  return t.c0 + v * (t.c1 + v * (t.c2 + v * t.c3));
}

}  // namespace crazysim::fw
