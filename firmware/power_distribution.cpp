#include "firmware/power_distribution.h"

#include <algorithm>
#include <cmath>

#include "firmware/registry.h"

namespace crazysim::fw {

void PowerDistribution::distribute(const control_t& control, motors_thrust_uncapped_t* out) const {
  if (control.controlMode == controlModeLegacy) {
    if (!std::isfinite(control.thrust)) {
      for (auto& m : out->list) m = 0;
      return;
    }
    const std::int16_t r = static_cast<std::int16_t>(control.roll / 2.0f);
    const std::int16_t p = static_cast<std::int16_t>(control.pitch / 2.0f);
    const float t =
        control.thrust < -1e6f ? -1e6f : (control.thrust > 1e6f ? 1e6f : control.thrust);
    out->list[0] = static_cast<std::int32_t>(t - r + p + control.yaw);
    out->list[1] = static_cast<std::int32_t>(t - r - p - control.yaw);
    out->list[2] = static_cast<std::int32_t>(t + r - p + control.yaw);
    out->list[3] = static_cast<std::int32_t>(t + r + p - control.yaw);
    return;
  }
  float forces[4];
  if (control.controlMode == controlModeForceTorque) {
    const float arm = 0.707106781f * static_cast<float>(props_.arm_length_m);
    const float rollPart = 0.25f / arm * control.torqueX;
    const float pitchPart = 0.25f / arm * control.torqueY;
    const float thrustPart = 0.25f * control.thrustSi;
    const float yawPart = 0.25f * control.torqueZ / static_cast<float>(props_.thrust2torque_m);
    forces[0] = thrustPart - rollPart - pitchPart - yawPart;
    forces[1] = thrustPart - rollPart + pitchPart + yawPart;
    forces[2] = thrustPart + rollPart + pitchPart - yawPart;
    forces[3] = thrustPart + rollPart - pitchPart + yawPart;
  } else {
    for (int i = 0; i < 4; ++i) forces[i] = control.normalizedForces[i];
  }
  const float max_n = static_cast<float>(props_.thrust_max_n);
  for (int i = 0; i < 4; ++i) {
    float f = (forces[i] > 0 && std::isfinite(forces[i])) ? forces[i] : 0.0f;
    if (f > 10.0f * max_n) f = 10.0f * max_n;  // far past the cap: keeps the cast defined
    out->list[i] = static_cast<std::int32_t>(f / max_n * 65535.0f);
  }
}

void PowerDistribution::cap(const motors_thrust_uncapped_t& in, motors_thrust_pwm_t* out) const {
  std::int32_t max_thrust = std::max({in.list[0], in.list[1], in.list[2], in.list[3]});
  std::int32_t reduction = max_thrust > 65535 ? max_thrust - 65535 : 0;
  for (int i = 0; i < 4; ++i) {
    std::int32_t v = in.list[i] - reduction;
    if (v < static_cast<std::int32_t>(idleThrust)) v = static_cast<std::int32_t>(idleThrust);
    if (v > 65535) v = 65535;
    out->list[i] = static_cast<std::uint16_t>(v);
  }
}

void PowerDistribution::register_params(Registry& r) {
  r.add_param("powerDist", "idleThrust", VarType::Uint32, &idleThrust,
              kParamCore | kParamPersistent);
}

}  // namespace crazysim::fw
