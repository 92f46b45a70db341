#include "firmware/supervisor.h"

#include <cmath>

#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

bool Supervisor::motors_allowed() const {
  return state_ == supervisorStateReadyToFly || state_ == supervisorStateFlying ||
         state_ == supervisorStateWarningLevelOut || state_ == supervisorStateLanded;
}

bool Supervisor::can_be_armed() const {
  return state_ == supervisorStatePreFlChecksPassed || state_ == supervisorStateReadyToFly;
}

bool Supervisor::request_arming(bool arm) {
  if (!arm) {
    is_armed_ = false;
    return true;
  }
  if (state_ == supervisorStateLocked || state_ == supervisorStateCrashed || is_tumbled_) {
    return false;
  }
  is_armed_ = true;
  return true;
}

bool Supervisor::request_crash_recovery() {
  if (state_ != supervisorStateCrashed) return state_ != supervisorStateLocked;
  if (is_tumbled_) return false;
  recovery_requested_ = true;
  return true;
}

void Supervisor::renew_emergency_stop_watchdog(std::uint32_t now_ms) {
  estop_watchdog_armed_ = true;
  estop_watchdog_ms_ = now_ms;
}

void Supervisor::enter(SupervisorState s, std::uint32_t now_ms) {
  state_ = s;
  state_since_ms_ = now_ms;
}

void Supervisor::update(const sensorData_t& sensors, const std::uint16_t motor_pwm[4],
                        std::uint32_t idle_thrust, std::uint32_t inactivity_ms,
                        std::uint32_t now_ms, std::uint32_t tick) {
  if (!rate_do_execute(kSupervisorRateHz, tick)) return;

  bool any_above_idle = false;
  for (int i = 0; i < 4; ++i) any_above_idle |= motor_pwm[i] > idle_thrust;
  if (any_above_idle) {
    last_flying_ms_ = now_ms;
    ever_flew_ = true;
  }
  is_flying_ = ever_flew_ && (now_ms - last_flying_ms_) < kSupervisorIsFlyingTimeoutMs;

  // Tumble: the raw body z acceleration (g, gravity included) stays low or negative.
  const float acc_z = sensors.acc.z;
  if (acc_z < 0.5f) {
    if (!below_half_) below_half_since_ms_ = now_ms;
    below_half_ = true;
  } else {
    below_half_ = false;
  }
  if (acc_z < -0.2f) {
    if (!upside_down_) upside_down_since_ms_ = now_ms;
    upside_down_ = true;
  } else {
    upside_down_ = false;
  }
  // Crash detection by acceleration (isTumbledCheck): |acc| further than crashDetectGs
  // from 1 g counts as tumbled at once.
  accNorm = std::sqrt(sensors.acc.x * sensors.acc.x + sensors.acc.y * sensors.acc.y +
                      sensors.acc.z * sensors.acc.z);
  crash_by_acc_ = crashDetectGs > 0.0f && std::fabs(accNorm - 1.0f) > crashDetectGs;
  const bool tumbled = crash_by_acc_ ||
                       (below_half_ && now_ms - below_half_since_ms_ >= kTumbleTimeoutMs) ||
                       (upside_down_ && now_ms - upside_down_since_ms_ >= kTumbleUpsideDownMs);
  is_tumbled_ = tumbled && tmblChckEn != 0;  // the tumble check switch

  if (estop_watchdog_armed_ && now_ms - estop_watchdog_ms_ > kEmergencyStopWatchdogMs) {
    emergency_stop_ = true;
  }

  transition(inactivity_ms, now_ms);
  can_fly_ = motors_allowed();
}

void Supervisor::transition(std::uint32_t inactivity_ms, std::uint32_t now_ms) {
  if (emergency_stop_ && state_ != supervisorStateLocked) {
    enter(supervisorStateLocked, now_ms);
    return;
  }
  const bool flying_state =
      state_ == supervisorStateFlying || state_ == supervisorStateWarningLevelOut;
  if (flying_state && is_tumbled_) {
    enter(supervisorStateCrashed, now_ms);
    return;
  }
  switch (state_) {
    case supervisorStatePreFlChecksNotPassed:
      if (!is_tumbled_) enter(supervisorStatePreFlChecksPassed, now_ms);
      break;
    case supervisorStatePreFlChecksPassed:
      if (is_tumbled_)
        enter(supervisorStatePreFlChecksNotPassed, now_ms);
      else if (is_armed_)
        enter(supervisorStateReadyToFly, now_ms);
      break;
    case supervisorStateReadyToFly:
      if (is_tumbled_)
        enter(supervisorStatePreFlChecksNotPassed, now_ms);
      else if (!is_armed_)
        enter(supervisorStatePreFlChecksPassed, now_ms);
      else if (is_flying_)
        enter(supervisorStateFlying, now_ms);
      else if (now_ms - state_since_ms_ > prefltTimeout)
        enter(supervisorStateReset, now_ms);  // pre-flight timeout: disarm (auto re-arms)
      break;
    case supervisorStateFlying:
      if (!is_armed_)
        enter(supervisorStateExceptFreeFall, now_ms);
      else if (!is_flying_)
        enter(supervisorStateLanded, now_ms);
      else if (inactivity_ms > 500)
        enter(supervisorStateWarningLevelOut, now_ms);
      break;
    case supervisorStateWarningLevelOut:
      if (!is_armed_)
        enter(supervisorStateExceptFreeFall, now_ms);
      else if (inactivity_ms > 2000)
        enter(supervisorStateExceptFreeFall, now_ms);
      else if (inactivity_ms <= 500)
        enter(supervisorStateFlying, now_ms);
      break;
    case supervisorStateExceptFreeFall:
      // Motors are off; the commander timed out or the drone was disarmed in the air.
      enter(supervisorStateLocked, now_ms);
      break;
    case supervisorStateLanded:
      if (is_tumbled_)
        enter(supervisorStatePreFlChecksNotPassed, now_ms);
      else if (!is_armed_)
        enter(supervisorStateReset, now_ms);
      else if (is_flying_)
        enter(supervisorStateFlying, now_ms);
      else if (now_ms - state_since_ms_ >= landedTimeout) {
        enter(supervisorStateReset, now_ms);
      }
      break;
    case supervisorStateReset:
      is_armed_ = auto_arm_;
      ever_flew_ = false;
      enter(supervisorStatePreFlChecksNotPassed, now_ms);
      break;
    case supervisorStateCrashed:
      if (recovery_requested_ && !is_tumbled_) {
        recovery_requested_ = false;
        ever_flew_ = false;
        is_flying_ = false;
        enter(supervisorStatePreFlChecksNotPassed, now_ms);
      }
      break;
    case supervisorStateLocked:
    default:
      break;  // locked until reboot
  }
}

void Supervisor::override_setpoint(setpoint_t* setpoint) const {
  if (!motors_allowed()) {
    *setpoint = setpoint_t{};
  } else if (state_ == supervisorStateWarningLevelOut) {
    // Level out: hold no horizontal position, wings level, stop turning, keep z.
    setpoint->mode.x = modeDisable;
    setpoint->mode.y = modeDisable;
    setpoint->mode.roll = modeAbs;
    setpoint->mode.pitch = modeAbs;
    setpoint->mode.yaw = modeVelocity;
    setpoint->attitude.roll = 0;
    setpoint->attitude.pitch = 0;
    setpoint->attitudeRate.yaw = 0;
  }
}

std::uint16_t Supervisor::bitfield(bool hl_active, bool hl_finished, bool hl_disabled) const {
  std::uint16_t b = 0;
  auto set = [&b](int bit, bool v) {
    if (v) b = static_cast<std::uint16_t>(b | (1u << bit));
  };
  set(kBitCanBeArmed, can_be_armed());
  set(kBitIsArmed, is_armed_);
  set(kBitIsAutoArmed, auto_arm_);
  set(kBitCanFly, can_fly_);
  set(kBitIsFlying, is_flying_);
  set(kBitIsTumbled, is_tumbled_);
  set(kBitIsLocked, is_locked());
  set(kBitIsCrashed, is_crashed());
  set(kBitHlControlActive, hl_active);
  set(kBitHlTrajFinished, hl_finished);
  set(kBitHlControlDisabled, hl_disabled);
  return b;
}

void Supervisor::register_params(Registry& r) {
  r.add_log("supervisor", "info", VarType::Uint16, &info_);
  r.add_log("supervisor", "accNorm", VarType::Float, &accNorm);
  const char* g = "supervisor";
  r.add_param(g, "infdmp", VarType::Uint8, &infdmp);
  r.add_param(g, "prefltTimeout", VarType::Uint16, &prefltTimeout, kParamPersistent);
  r.add_param(g, "landedTimeout", VarType::Uint16, &landedTimeout, kParamPersistent);
  r.add_param(g, "tmblChckEn", VarType::Uint8, &tmblChckEn, kParamPersistent);
  r.add_param(g, "spinupTimeout", VarType::Uint16, &spinupTimeout, kParamPersistent);
  r.add_param(g, "crashDetectGs", VarType::Float, &crashDetectGs, kParamPersistent);
}

}  // namespace crazysim::fw
