// One-cell LiPo: open-circuit voltage by state of charge, internal resistance, sag under
// the load the rotors draw, and a capacity. Its terminal voltage is what `pm.vbat` reads
// and what the motors get. SI units (the capacity in ampere-hours, as cells are sold).
//
// To the end: near empty the internal resistance grows, and past the rated capacity (the
// last few percent a cell holds below its 0 % point) the open-circuit voltage collapses, so
// that under a hover load the terminal voltage falls below what the motors need to hold
// altitude, and then below the electronics' brown-out voltage (docs/architecture.md, "The
// battery").
#pragma once

#include <array>

namespace crazysim::rt {

// Read-only description of the cell and the power train.
struct BatteryConfig {
  double capacity_Ah = 0.250;
  double internal_resistance_ohm = 0.15;  // of a full cell
  double initial_charge = 1.0;            // state of charge 0..1
  double electronics_current_A = 0.1;     // MCU, radio, sensors
  // Electrical power = ideal induced power of the rotors / this (motor, driver and
  // propeller losses together); gives about 2 A at hover, 7 minutes of flight.
  double powertrain_efficiency = 0.15;
  double air_density_kgpm3 = 1.225;
  // Near empty the resistance grows: R = R_full (1 + exp(-charge / this)).
  double resistance_knee_charge = 0.03;
  // Past 0 % charge the open-circuit voltage falls linearly to zero over this share of the
  // capacity (what is left below the 0 % point of the table).
  double reserve_charge = 0.03;
};

// Mutable state of one cell.
class Battery {
 public:
  explicit Battery(const BatteryConfig& config = {});

  // Draws the current of four rotors pushing `thrust_N` (disc radius `rotor_radius_m`)
  // for `dt_s`, and updates the terminal voltage.
  // `electronics_on` false: browned out, the electronics draw nothing either.
  void step(const std::array<double, 4>& thrust_N, double rotor_radius_m, double dt_s,
            bool electronics_on = true);

  double voltage_v() const { return voltage_v_; }  // terminal voltage
  double current_a() const { return current_a_; }
  // State of charge 0..1 (0 once the rated capacity is drawn, also while the reserve goes).
  double charge() const { return charge_ > 0 ? charge_ : 0; }
  bool empty() const { return charge_ <= 0; }

  // Open-circuit voltage of a one-cell LiPo at a state of charge (table, linear between);
  // below 0 (into the reserve) it collapses linearly to zero.
  static double open_circuit_voltage(double charge, double reserve_charge = 0.03);
  double internal_resistance_ohm() const;

 private:
  BatteryConfig config_;
  double charge_;  // below 0: drawing on the reserve, down to -reserve_charge
  double voltage_v_;
  double current_a_ = 0;
};

}  // namespace crazysim::rt
