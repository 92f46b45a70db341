#include "firmware/battery_compensation.h"

#include <cmath>

namespace crazysim::fw {

float BatteryCompensation::motor_voltage_for_thrust(float thrust_n) const {
  // The cubics are increasing over 0..10 V: safeguarded Newton inside a bisection bracket.
  double lo = 0.0, hi = 10.0, v = 3.0;
  const double target = thrust_n;
  for (int i = 0; i < 40; ++i) {
    const double f = motor_thrust_n(props_, v) - target;
    if (std::fabs(f) < 1e-9) break;
    if (f > 0)
      hi = v;
    else
      lo = v;
    const double df = props_.c1 + v * (2.0 * props_.c2 + 3.0 * props_.c3 * v);
    double next = df > 0 ? v - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    v = next;
  }
  return static_cast<float>(v);
}

std::int32_t BatteryCompensation::compensate(std::int32_t pwm, float vbat_v) const {
  if (!enabled) return pwm;
  if (vbat_v < 2.0f) return 0;
  const float thrust = static_cast<float>(pwm) / 65535.0f * static_cast<float>(props_.thrust_max_n);
  if (!(thrust >= static_cast<float>(props_.thrust_min_n))) return 0;  // also NaN
  const float v_motor = motor_voltage_for_thrust(thrust);
  return static_cast<std::int32_t>(65535.0f * v_motor / vbat_v);
}

void BatteryCompensation::apply(const motors_thrust_uncapped_t& in, float vbat_v,
                                motors_thrust_uncapped_t* out) const {
  for (int i = 0; i < 4; ++i) out->list[i] = compensate(in.list[i], vbat_v);
}

}  // namespace crazysim::fw
