#include "firmware/battery_compensation.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace crazysim::fw {

float cube_root(float xf) {
  if (xf == 0.0f || !std::isfinite(xf)) return xf;  // +-0, +-inf and NaN as they are
  const double x = std::fabs(static_cast<double>(xf));
  // A first guess within a few per cent from the exponent bits divided by 3, then two
  // Halley steps (cubic convergence) in double: the float it rounds to is within an ulp
  // of the exact root, as libm's cbrtf.
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  const float r = static_cast<float>(y);
  return xf < 0 ? -r : r;
}

float BatteryCompensation::motor_voltage_for_thrust(float thrust_n) const {
  // motorsCompensateBatteryVoltage: the cubic inverted in closed form (Cardano), in float
  // as the real firmware computes it; p and r depend on the table only, q on the thrust.
  const float c0 = static_cast<float>(props_.c0), c1 = static_cast<float>(props_.c1),
              c2 = static_cast<float>(props_.c2), c3 = static_cast<float>(props_.c3);
  const float p = -c2 / (3 * c3);
  const float q = p * p * p + (c2 * c1 - 3 * c3 * (c0 - thrust_n)) / (6 * c3 * c3);
  const float r = c1 / (3 * c3);
  const float rp = r - p * p;
  const float qrp = std::sqrt(q * q + rp * rp * rp);
  return cube_root(q + qrp) + cube_root(q - qrp) + p;
}

std::int32_t BatteryCompensation::compensate(std::int32_t pwm, float vbat_v) const {
  if (!enabled) return pwm;
  if (vbat_v < 2.0f) return 0;
  const float thrust = static_cast<float>(pwm) / 65535.0f * static_cast<float>(props_.thrust_max_n);
  if (!(thrust >= static_cast<float>(props_.thrust_min_n))) return 0;  // also NaN
  const float v_motor = motor_voltage_for_thrust(thrust);
  // UINT16_MAX * (motor voltage / supply voltage), in that order, truncated as the real
  // caller's conversion to uint32_t.
  return static_cast<std::int32_t>(65535.0f * (v_motor / vbat_v));
}

void BatteryCompensation::apply(const motors_thrust_uncapped_t& in, float vbat_v,
                                motors_thrust_uncapped_t* out) const {
  for (int i = 0; i < 4; ++i) out->list[i] = compensate(in.list[i], vbat_v);
}

}  // namespace crazysim::fw
