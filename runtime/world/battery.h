// One-cell LiPo: open-circuit voltage by state of charge, internal resistance, sag under
// the load the rotors draw, and a capacity. Its terminal voltage is what `pm.vbat` reads
// and what the motors get. SI units.
#pragma once

#include <array>

namespace crazysim::rt {

// Read-only description of the cell and the power train.
struct BatteryConfig {
  double capacity_Ah = 0.250;
  double internal_resistance_ohm = 0.15;
  double initial_charge = 1.0;         // state of charge 0..1
  double electronics_current_A = 0.1;  // MCU, radio, sensors
  // Electrical power = ideal induced power of the rotors / this (motor, driver and
  // propeller losses together); gives about 2 A at hover, 7 minutes of flight.
  double powertrain_efficiency = 0.15;
  double air_density_kgpm3 = 1.225;
};

// Mutable state of one cell.
class Battery {
 public:
  explicit Battery(const BatteryConfig& config = {});

  // Draws the current of four rotors pushing `thrust_N` (disc radius `rotor_radius_m`)
  // for `dt_s`, and updates the terminal voltage.
  void step(const std::array<double, 4>& thrust_N, double rotor_radius_m, double dt_s);

  double voltage_v() const { return voltage_v_; }  // terminal voltage
  double current_a() const { return current_a_; }
  double charge() const { return charge_; }  // state of charge 0..1

  // Open-circuit voltage of a one-cell LiPo at a state of charge (table, linear between).
  static double open_circuit_voltage(double charge);

 private:
  BatteryConfig config_;
  double charge_;
  double voltage_v_;
  double current_a_ = 0;
};

}  // namespace crazysim::rt
