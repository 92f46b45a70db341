#include "firmware/supervisor.h"

#include <cmath>

#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {

using C = SupervisorCombiner;
constexpr SupervisorConditionBits kNone = 0;
constexpr SupervisorConditionBits kArmed = supervisor_cb(supervisorConditionArmed);
constexpr SupervisorConditionBits kFlying = supervisor_cb(supervisorConditionIsFlying);
constexpr SupervisorConditionBits kTumbled = supervisor_cb(supervisorConditionIsTumbled);
constexpr SupervisorConditionBits kWdtWarning =
    supervisor_cb(supervisorConditionCommanderWdtWarning);
constexpr SupervisorConditionBits kWdtTimeout =
    supervisor_cb(supervisorConditionCommanderWdtTimeout);
constexpr SupervisorConditionBits kEStop = supervisor_cb(supervisorConditionEmergencyStop);
constexpr SupervisorConditionBits kCrashed = supervisor_cb(supervisorConditionIsCrashed);
constexpr SupervisorConditionBits kPreflightTimeout =
    supervisor_cb(supervisorConditionPreflightTimeout);
constexpr SupervisorConditionBits kLandingTimeout =
    supervisor_cb(supervisorConditionLandingTimeout);
constexpr SupervisorConditionBits kDeckFault = supervisor_cb(supervisorConditionDeckFault);
constexpr SupervisorConditionBits kRpmValid = supervisor_cb(supervisorConditionRPMatArmingValid);
constexpr SupervisorConditionBits kSpinupTimeout = supervisor_cb(supervisorConditionSpinupTimeout);
constexpr SupervisorConditionBits kNotResponding =
    supervisor_cb(supervisorConditionMotorsNotResponding);

// A transition taken on any of `t` (or any of `nt` clear), never blocked.
constexpr SupervisorTransition on_any(SupervisorState s, SupervisorConditionBits t,
                                      SupervisorConditionBits nt = kNone) {
  return {s, t, nt, C::Any, kNone, kNone, C::Never};
}
// Taken when all of `t` are set and none of `nt`, never blocked.
constexpr SupervisorTransition on_all(SupervisorState s, SupervisorConditionBits t,
                                      SupervisorConditionBits nt = kNone) {
  return {s, t, nt, C::All, kNone, kNone, C::Never};
}
constexpr SupervisorTransition always(SupervisorState s) {
  return {s, kNone, kNone, C::Always, kNone, kNone, C::Never};
}

// The transition lists, per state, in the order they are tried.
const SupervisorTransition kNotInitialized[] = {always(supervisorStatePreFlChecksNotPassed)};
const SupervisorTransition kPreFlChecksNotPassed[] = {
    on_any(supervisorStateExceptFreeFall, kEStop),
    {supervisorStatePreFlChecksPassed, kNone, kNone, C::Always, kTumbled | kDeckFault, kNone,
     C::Any},
};
const SupervisorTransition kPreFlChecksPassed[] = {
    on_any(supervisorStateExceptFreeFall, kEStop),
    on_any(supervisorStatePreFlChecksNotPassed, kTumbled | kDeckFault),
    {supervisorStateArming, kArmed, kNone, C::All, kTumbled, kNone, C::Any},
};
const SupervisorTransition kArming[] = {
    on_any(supervisorStateExceptFreeFall, kEStop),
    on_any(supervisorStatePreFlChecksNotPassed, kTumbled | kSpinupTimeout, kArmed),
    on_all(supervisorStateReadyToFly, kRpmValid),
};
const SupervisorTransition kReadyToFly[] = {
    on_any(supervisorStateExceptFreeFall, kEStop | kNotResponding),
    on_any(supervisorStatePreFlChecksNotPassed, kTumbled | kPreflightTimeout | kDeckFault, kArmed),
    on_all(supervisorStateFlying, kFlying),
};
const SupervisorTransition kFlyingList[] = {
    on_any(supervisorStateExceptFreeFall, kWdtTimeout | kEStop | kDeckFault | kNotResponding),
    on_any(supervisorStateCrashed, kTumbled),
    on_all(supervisorStateReset, kNone, kArmed),
    on_all(supervisorStateWarningLevelOut, kWdtWarning),
    on_all(supervisorStateLanded, kNone, kFlying),
};
const SupervisorTransition kLanded[] = {
    on_any(supervisorStateReset, kLandingTimeout, kArmed),
    on_all(supervisorStateExceptFreeFall, kNotResponding),
    on_all(supervisorStateFlying, kFlying),
};
const SupervisorTransition kReset[] = {always(supervisorStatePreFlChecksNotPassed)};
const SupervisorTransition kWarningLevelOut[] = {
    on_any(supervisorStateExceptFreeFall, kWdtTimeout | kTumbled | kEStop | kDeckFault),
    on_all(supervisorStateExceptFreeFall, kNotResponding),
    on_all(supervisorStateFlying, kNone, kWdtWarning | kWdtTimeout),
};
const SupervisorTransition kExceptFreeFall[] = {always(supervisorStateLocked)};
const SupervisorTransition kLocked[] = {
    {supervisorStateLocked, kNone, kNone, C::Never, kNone, kNone, C::Always}};
const SupervisorTransition kCrashedList[] = {
    on_all(supervisorStatePreFlChecksNotPassed, kNone, kCrashed | kTumbled),
    on_all(supervisorStateLocked, kEStop),
};

struct TransitionList {
  const SupervisorTransition* list;
  int length;
};
template <int N>
constexpr TransitionList entry(const SupervisorTransition (&l)[N]) {
  return {l, N};
}
const TransitionList kTransitions[supervisorState_NrOfStates] = {
    entry(kNotInitialized),
    entry(kPreFlChecksNotPassed),
    entry(kPreFlChecksPassed),
    entry(kArming),
    entry(kReadyToFly),
    entry(kFlyingList),
    entry(kLanded),
    entry(kReset),
    entry(kWarningLevelOut),
    entry(kExceptFreeFall),
    entry(kLocked),
    entry(kCrashedList),
};

bool all_set(SupervisorConditionBits c, SupervisorConditionBits req) { return (~c & req) == 0; }
bool any_set(SupervisorConditionBits c, SupervisorConditionBits req) { return (c & req) != 0; }

bool met(SupervisorConditionBits c, SupervisorConditionBits req, SupervisorConditionBits neg,
         SupervisorCombiner how) {
  switch (how) {
    case C::All:
      return all_set(c, req) && !any_set(c, neg);
    case C::Any:
      // Any required bit set, or any negated bit clear.
      return any_set(c, req) || !all_set(c, neg);
    case C::Always:
      return true;
    case C::Never:
    default:
      return false;
  }
}

const char* const kStateNames[supervisorState_NrOfStates] = {
    "Not initialized",
    "Pre-flight checks not passed",
    "Pre-flight checks passed",
    "Arming",
    "Ready to fly",
    "Flying",
    "Landed",
    "Reset",
    "Warning, level out",
    "Exception, free fall",
    "Locked",
    "Crashed",
};
const char* const kConditionNames[supervisorCondition_NrOfConditions] = {
    "armed",
    "isFlying",
    "isTumbled",
    "commanderWdtWarning",
    "commanderWdtTimeout",
    "emergencyStop",
    "isCrashed",
    "preflightTimeout",
    "landingTimeout",
    "deckFault",
    "rpmAtArmingValid",
    "spinupTimeout",
    "motorsNotResponding",
};

}  // namespace

SupervisorState supervisor_state_update(SupervisorState current,
                                        SupervisorConditionBits conditions) {
  if (current >= supervisorState_NrOfStates) return current;
  const TransitionList& l = kTransitions[current];
  for (int i = 0; i < l.length; ++i) {
    const SupervisorTransition& t = l.list[i];
    if (met(conditions, t.triggers, t.negated_triggers, t.trigger_combiner) &&
        !met(conditions, t.blockers, t.negated_blockers, t.blocker_combiner)) {
      return t.new_state;
    }
  }
  return current;
}

const char* supervisor_state_name(SupervisorState s) {
  return s < supervisorState_NrOfStates ? kStateNames[s] : "?";
}
const char* supervisor_condition_name(SupervisorCondition c) {
  return c < supervisorCondition_NrOfConditions ? kConditionNames[c] : "?";
}

bool Supervisor::request_arming(bool arm) {
  if (arm == is_armed_) return true;
  if (arm && !can_be_armed()) return false;
  is_armed_ = arm;
  return true;
}

bool Supervisor::request_crash_recovery() {
  if (!is_crashed_) return true;
  if (is_tumbled_) return false;
  is_crashed_ = false;
  return true;
}

// isFlyingCheck: a motor above idle thrust within the last 2 s.
bool Supervisor::is_flying_check(const std::uint16_t motor_ratio[4], std::uint32_t idle_thrust,
                                 std::uint32_t now) {
  for (int i = 0; i < 4; ++i) {
    if (motor_ratio[i] > idle_thrust) {
      latest_thrust_tick_ = now;
      break;
    }
  }
  return latest_thrust_tick_ != 0 && now - latest_thrust_tick_ < kSupervisorIsFlyingHysteresisMs;
}

// isTumbledCheck: a crash by acceleration, or tilted past 60 degrees for 1 s, or upside down
// for 0.1 s (one clock for both, started at the first tilted sample; free fall resets it).
bool Supervisor::is_tumbled_check(const sensorData_t& s, std::uint32_t now) {
  accNorm = std::sqrt(s.acc.x * s.acc.x + s.acc.y * s.acc.y + s.acc.z * s.acc.z);
  if (crashDetectGs > 0.0f && std::fabs(accNorm - 1.0f) > crashDetectGs) return true;
  const bool free_falling = std::fabs(s.acc.z) < kTumbleFreeFallThresholdG &&
                            std::fabs(s.acc.y) < kTumbleFreeFallThresholdG &&
                            std::fabs(s.acc.x) < kTumbleFreeFallThresholdG;
  if (free_falling) initial_tumble_tick_ = 0;
  if (s.acc.z < kTumbleAcceptedTiltAccZ) {
    if (initial_tumble_tick_ == 0) initial_tumble_tick_ = now;
    const std::uint32_t tumbled_for = now - initial_tumble_tick_;
    if (s.acc.z < kTumbleAcceptedUpsideDownAccZ && tumbled_for > kTumbleAcceptedUpsideDownMs)
      return true;
    if (tumbled_for > kTumbleAcceptedTiltMs) return true;
  } else {
    initial_tumble_tick_ = 0;
  }
  return false;
}

SupervisorConditionBits Supervisor::gather(const sensorData_t& sensors,
                                           const std::uint16_t motor_ratio[4],
                                           std::uint32_t idle_thrust, std::uint32_t setpoint_age_ms,
                                           std::uint32_t now) {
  SupervisorConditionBits c = 0;
  if (is_armed_) c |= kArmed;
  if (is_flying_check(motor_ratio, idle_thrust, now)) c |= kFlying;
  if (is_tumbled_check(sensors, now) && tmblChckEn) c |= kTumbled;
  if (setpoint_age_ms > kCommanderWdtStabilizeMs) c |= kWdtWarning;
  if (setpoint_age_ms > kCommanderWdtShutdownMs) c |= kWdtTimeout;
  if (estop_watchdog_tick_ != 0 && !(now < estop_watchdog_tick_ + kEmergencyStopWatchdogMs))
    c |= kEStop;
  if (emergency_stop_requested_ || paramEmergencyStop) c |= kEStop;
  if (is_crashed_) c |= kCrashed;
  if (state_ == supervisorStateReadyToFly && now - latest_arming_tick_ > prefltTimeout)
    c |= kPreflightTimeout;
  if (latest_landing_tick_ != 0 && now - latest_landing_tick_ > landedTimeout) c |= kLandingTimeout;
  // Brushed motors report no RPM: the arming check passes at once (no DSHOT telemetry).
  c |= kRpmValid;
  if (state_ == supervisorStateArming && arming_spinup_start_tick_ != 0 &&
      now - arming_spinup_start_tick_ > spinupTimeout)
    c |= kSpinupTimeout;
  return c;
}

void Supervisor::post_transition(SupervisorState previous, std::uint32_t now) {
  (void)previous;
  const SupervisorState s = state_;
  arming_spinup_start_tick_ = s == supervisorStateArming ? now : 0;
  if (s == supervisorStateReadyToFly) latest_arming_tick_ = now;
  if (s == supervisorStateLanded) latest_landing_tick_ = now;
  if (s == supervisorStateCrashed) is_crashed_ = true;  // supervisorRequestCrashRecovery(false)
  const bool armed_state = s == supervisorStateArming || s == supervisorStateReadyToFly ||
                           s == supervisorStateFlying || s == supervisorStateWarningLevelOut ||
                           s == supervisorStateLanded;
  if (!armed_state) request_arming(false);
  if (kAutoArming && s == supervisorStatePreFlChecksPassed) request_arming(true);
}

void Supervisor::update(const sensorData_t& sensors, const std::uint16_t motor_ratio[4],
                        std::uint32_t idle_thrust, std::uint32_t setpoint_age_ms,
                        std::uint32_t now_ms, std::uint32_t tick) {
  if (!rate_do_execute(kSupervisorRateHz, tick)) return;
  conditions_ = gather(sensors, motor_ratio, idle_thrust, setpoint_age_ms, now_ms);
  const SupervisorState next = supervisor_state_update(state_, conditions_);
  if (next != state_) {
    const SupervisorState previous = state_;
    state_ = next;
    post_transition(previous, now_ms);
  }
  is_flying_ = state_ == supervisorStateFlying || state_ == supervisorStateWarningLevelOut;
  is_tumbled_ = (conditions_ & kTumbled) != 0;
  infdmp = 0;  // the dump goes to a console a simulated drone does not print
}

void Supervisor::override_setpoint(setpoint_t* setpoint) const {
  switch (state_) {
    case supervisorStateArming:
    case supervisorStateReadyToFly:
    case supervisorStateLanded:
    case supervisorStateFlying:
      break;
    case supervisorStateWarningLevelOut:
      // Level out: no horizontal position, wings level, stop turning, keep z.
      setpoint->mode.x = modeDisable;
      setpoint->mode.y = modeDisable;
      setpoint->mode.roll = modeAbs;
      setpoint->mode.pitch = modeAbs;
      setpoint->mode.yaw = modeVelocity;
      setpoint->attitude.roll = 0;
      setpoint->attitude.pitch = 0;
      setpoint->attitudeRate.yaw = 0;
      break;
    default:
      *setpoint = setpoint_t{};
      break;
  }
}

std::uint16_t Supervisor::bitfield(bool hl_active, bool hl_finished, bool hl_disabled) const {
  std::uint16_t b = 0;
  auto set = [&b](int bit, bool v) {
    if (v) b = static_cast<std::uint16_t>(b | (1u << bit));
  };
  set(kBitCanBeArmed, can_be_armed());
  set(kBitIsArmed, is_armed_);
  set(kBitIsAutoArmed, kAutoArming);
  set(kBitCanFly, can_fly());
  set(kBitIsFlying, is_flying_);
  set(kBitIsTumbled, is_tumbled_);
  set(kBitIsLocked, is_locked());
  set(kBitIsCrashed, is_crashed_);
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
