// Battery compensation (2.1+ firmware): the commanded PWM stands for a thrust
// (pwm/65535 * THRUST_MAX); find the motor voltage giving that thrust by the prop
// table's cubic, then the PWM duty that yields that voltage from the battery.
#pragma once

#include <cstdint>

#include "firmware/platform/props.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

// The real cube root of x (float in, float out, within an ulp of the exact value).
float cube_root(float x);

class BatteryCompensation {
 public:
  explicit BatteryCompensation(const PropTable& props) : props_(props) {}
  // One motor: command (PWM counts, may exceed 65535) -> compensated command.
  std::int32_t compensate(std::int32_t pwm, float vbat_v) const;
  void apply(const motors_thrust_uncapped_t& in, float vbat_v, motors_thrust_uncapped_t* out) const;
  // Motor voltage (V) that gives `thrust_n` by the cubic.
  float motor_voltage_for_thrust(float thrust_n) const;

  std::uint8_t enabled = 1;

 private:
  PropTable props_;
};

}  // namespace crazysim::fw
