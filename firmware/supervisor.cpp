#include "firmware/supervisor.h"

#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr std::uint32_t kIsFlyingTimeoutMs = 2000;
}

bool Supervisor::motors_allowed() const {
  return state_ == supervisorStateReadyToFly || state_ == supervisorStateFlying ||
         state_ == supervisorStateWarningLevelOut;
}

void Supervisor::update(const sensorData_t& sensors, const std::uint16_t motor_pwm[4],
                        std::uint32_t idle_thrust, std::uint32_t tick) {
  if (!rate_do_execute(kSupervisorRateHz, tick)) return;
  bool any_above_idle = false;
  for (int i = 0; i < 4; ++i) any_above_idle |= motor_pwm[i] > idle_thrust;
  if (any_above_idle) {
    last_flying_tick_ = tick;
    ever_flew_ = true;
  }
  is_flying_ = ever_flew_ && (tick - last_flying_tick_) < kIsFlyingTimeoutMs;
  transition(tick);
  can_fly_ = motors_allowed();

  info_bitfield = 0;
  if (can_fly_) info_bitfield |= 1u << 0;    // can be armed / can fly
  if (is_armed_) info_bitfield |= 1u << 1;   // is armed
  if (is_flying_) info_bitfield |= 1u << 3;  // is flying
}

void Supervisor::transition(std::uint32_t /*tick*/) {
  switch (state_) {
    case supervisorStatePreFlChecksNotPassed:
      state_ = supervisorStatePreFlChecksPassed;
      break;
    case supervisorStatePreFlChecksPassed:
      if (is_armed_) state_ = supervisorStateReadyToFly;
      break;
    case supervisorStateReadyToFly:
      if (!is_armed_)
        state_ = supervisorStatePreFlChecksPassed;
      else if (is_flying_)
        state_ = supervisorStateFlying;
      break;
    case supervisorStateFlying:
      if (!is_flying_) state_ = supervisorStateLanded;
      break;
    case supervisorStateLanded:
      state_ = supervisorStateReset;
      break;
    case supervisorStateReset:
      state_ = supervisorStatePreFlChecksNotPassed;
      break;
    default:
      break;
  }
}

void Supervisor::override_setpoint(setpoint_t* setpoint) const {
  if (!motors_allowed()) {
    *setpoint = setpoint_t{};
  }
}

void Supervisor::register_params(Registry& r) {
  r.add_log("supervisor", "info", VarType::Uint16, &info_bitfield);
  r.add_log("supervisor", "state", VarType::Uint8, &state_);
}

}  // namespace crazysim::fw
