#include "runtime/world/battery.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt {

namespace {
// Typical one-cell LiPo discharge curve at rest, every 5 % of charge from empty to full.
constexpr std::array<double, 21> kOcvV = {3.27, 3.61, 3.69, 3.71, 3.73, 3.75, 3.77,
                                          3.79, 3.80, 3.82, 3.84, 3.85, 3.87, 3.91,
                                          3.95, 3.98, 4.02, 4.08, 4.11, 4.15, 4.20};
}  // namespace

double Battery::open_circuit_voltage(double charge, double reserve_charge) {
  if (charge < 0)
    return reserve_charge > 0 ? kOcvV[0] * std::max(0.0, 1 + charge / reserve_charge) : 0;
  const double x = std::min(charge, 1.0) * (kOcvV.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), kOcvV.size() - 2);
  const double f = x - static_cast<double>(i);
  return kOcvV[i] + f * (kOcvV[i + 1] - kOcvV[i]);
}

Battery::Battery(const BatteryConfig& config)
    : config_(config),
      charge_(std::clamp(config.initial_charge, 0.0, 1.0)),
      voltage_v_(open_circuit_voltage(charge_, config.reserve_charge)) {}

double Battery::internal_resistance_ohm() const {
  const double knee = config_.resistance_knee_charge;
  const double c = std::max(charge_, 0.0);
  return config_.internal_resistance_ohm * (1 + (knee > 0 ? std::exp(-c / knee) : 0));
}

void Battery::step(const std::array<double, 4>& thrust_N, double rotor_radius_m, double dt_s,
                   bool electronics_on) {
  // Momentum theory: a rotor pushing T through a disc of area A needs T^1.5 / sqrt(2 rho A).
  const double area = M_PI * rotor_radius_m * rotor_radius_m;
  const double k = 1.0 / std::sqrt(2 * config_.air_density_kgpm3 * area);
  double power_w = 0;
  for (double t : thrust_N) power_w += t > 0 ? t * std::sqrt(t) * k : 0;
  power_w /= config_.powertrain_efficiency;
  const double ocv = open_circuit_voltage(charge_, config_.reserve_charge);
  // Terminal voltage V with V = ocv - R I and I = P / V + I_e: the larger root. A cell that
  // cannot deliver P gives its maximum power (V = half the open-circuit voltage), and the
  // motors, fed by V, push less: the thrust follows the voltage on the next step.
  const double r = internal_resistance_ohm();
  const double b = ocv - r * (electronics_on ? config_.electronics_current_A : 0);
  const double disc = b * b - 4 * r * power_w;
  voltage_v_ = std::max(0.0, disc > 0 ? 0.5 * (b + std::sqrt(disc)) : 0.5 * b);
  current_a_ = (ocv - voltage_v_) / r;
  charge_ =
      std::max(-config_.reserve_charge, charge_ - current_a_ * dt_s / (config_.capacity_Ah * 3600));
}

}  // namespace crazysim::rt
