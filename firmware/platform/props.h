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
constexpr PropTable prop_table(Propellers p) {
  switch (p) {
    case Propellers::Legacy:
      return {-0.014831, 0.047245, -0.018474, 0.0059609, 0.012818, 0.12, 0.0073509, 0.029, 0.046};
    case Propellers::ThrustUpgrade:
      return {0.0067281, 0.010116, 0.010263, 0.0028359, 0.019226, 0.18, 0.0051649, 0.0325, 0.046};
    case Propellers::Cf21Plus:
    default:
      return {-0.024765, 0.065238, -0.026793, 0.0067768, 0.012818, 0.12, 0.0069929, 0.029, 0.046};
  }
}

// Thrust (N) of one motor at motor voltage `v` (V), by the table's cubic.
constexpr double motor_thrust_n(const PropTable& t, double v) {
  return t.c0 + v * (t.c1 + v * (t.c2 + v * t.c3));
}

}  // namespace crazysim::fw
