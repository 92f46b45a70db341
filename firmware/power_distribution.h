// Power distribution of the quad X (power_distribution_quadrotor.c): legacy mix or
// force/torque mixer, then the cap. Geometry: x forward, y left; M1 front-right,
// M2 back-right, M3 back-left, M4 front-left; M1 and M3 spin CCW, M2 and M4 CW.
#pragma once

#include <cstdint>

#include "firmware/platform/props.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class Registry;

class PowerDistribution {
 public:
  explicit PowerDistribution(const PropTable& props) : props_(props) {}
  // Control -> uncapped per-motor commands (PWM counts, may leave 0..65535).
  void distribute(const control_t& control, motors_thrust_uncapped_t* out) const;
  // If the largest motor exceeds 65535, lowers all four by the excess (keeps the torques);
  // then raises each to at least idleThrust.
  void cap(const motors_thrust_uncapped_t& in, motors_thrust_pwm_t* out) const;
  void register_params(Registry& r);

  std::uint32_t idleThrust = 0;  // PWM counts (0 with auto-arming)

 private:
  PropTable props_;
};

}  // namespace crazysim::fw
