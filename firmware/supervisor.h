// The supervisor (supervisor.c, supervisor_state_machine.c) at 25 Hz. Each run gathers the
// conditions (armed, flying, tumbled, commander watchdog, emergency stop, crashed, pre-flight
// and landing timeouts, motors' arming check) into a bitfield, and the state machine takes
// the first transition of the current state whose triggers match and whose blockers do not;
// the actions after a transition then arm (auto-arming), disarm and latch the crash flag.
// Decides whether the motors may run and replaces the setpoint in the states that demand it.
#pragma once

#include <cstdint>

#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class Registry;

// The states and their numbers (supervisorState_t).
enum SupervisorState : std::uint8_t {
  supervisorStateNotInitialized = 0,
  supervisorStatePreFlChecksNotPassed,
  supervisorStatePreFlChecksPassed,
  supervisorStateArming,
  supervisorStateReadyToFly,
  supervisorStateFlying,
  supervisorStateLanded,
  supervisorStateReset,
  supervisorStateWarningLevelOut,
  supervisorStateExceptFreeFall,
  supervisorStateLocked,
  supervisorStateCrashed,
  supervisorState_NrOfStates,
};

// The conditions, one bit each (supervisorConditions_t; SUPERVISOR_CB_* = 1 << these).
enum SupervisorCondition : std::uint8_t {
  supervisorConditionArmed = 0,
  supervisorConditionIsFlying,
  supervisorConditionIsTumbled,
  supervisorConditionCommanderWdtWarning,
  supervisorConditionCommanderWdtTimeout,
  supervisorConditionEmergencyStop,
  supervisorConditionIsCrashed,
  supervisorConditionPreflightTimeout,
  supervisorConditionLandingTimeout,
  supervisorConditionDeckFault,
  supervisorConditionRPMatArmingValid,
  supervisorConditionSpinupTimeout,
  supervisorConditionMotorsNotResponding,
  supervisorCondition_NrOfConditions,
};
using SupervisorConditionBits = std::uint32_t;
constexpr SupervisorConditionBits supervisor_cb(SupervisorCondition c) { return 1u << c; }

// How a transition combines its condition bits (SupervisorConditionCombiner_t).
enum class SupervisorCombiner : std::uint8_t { All, Any, Always, Never };

struct SupervisorTransition {
  SupervisorState new_state;
  SupervisorConditionBits triggers, negated_triggers;
  SupervisorCombiner trigger_combiner;
  SupervisorConditionBits blockers, negated_blockers;
  SupervisorCombiner blocker_combiner;
};

// supervisorStateUpdate: the state after `current` given `conditions` (pure; tested alone).
SupervisorState supervisor_state_update(SupervisorState current,
                                        SupervisorConditionBits conditions);
const char* supervisor_state_name(SupervisorState s);
const char* supervisor_condition_name(SupervisorCondition c);

// Bits of the info bitfield (supervisor.info, port 9 command 0x0C), as cflib reads them.
enum SupervisorInfoBit : std::uint8_t {
  kBitCanBeArmed = 0,
  kBitIsArmed,
  kBitIsAutoArmed,
  kBitCanFly,
  kBitIsFlying,
  kBitIsTumbled,
  kBitIsLocked,
  kBitIsCrashed,
  kBitHlControlActive,
  kBitHlTrajFinished,
  kBitHlControlDisabled,
  kBitDeckFault,
};

constexpr std::uint32_t kSupervisorIsFlyingHysteresisMs = 2000;  // low thrust before landed
constexpr std::uint32_t kCommanderWdtStabilizeMs = 500;          // level out
constexpr std::uint32_t kCommanderWdtShutdownMs = 2000;          // free fall
constexpr float kTumbleAcceptedTiltAccZ = 0.5f;                  // 60 degrees, at rest
constexpr std::uint32_t kTumbleAcceptedTiltMs = 1000;
constexpr float kTumbleAcceptedUpsideDownAccZ = -0.2f;
constexpr std::uint32_t kTumbleAcceptedUpsideDownMs = 100;
constexpr float kTumbleFreeFallThresholdG = 0.1f;  // every axis below: free fall, not tumble
constexpr std::uint32_t kEmergencyStopWatchdogMs = 1000;

class Supervisor {
 public:
  // One call per 1 kHz tick; the supervisor runs on the 25 Hz ticks.
  // `motor_ratio`: the motors' last outputs; `setpoint_age_ms`: now - the setpoint's stamp.
  void update(const sensorData_t& sensors, const std::uint16_t motor_ratio[4],
              std::uint32_t idle_thrust, std::uint32_t setpoint_age_ms, std::uint32_t now_ms,
              std::uint32_t tick);
  // supervisorOverrideSetpoint: level out in WarningLevelOut, the null setpoint in every
  // state where the motors may not run.
  void override_setpoint(setpoint_t* setpoint) const;

  // supervisorCanFly: ReadyToFly, Flying, WarningLevelOut or Landed.
  bool can_fly() const {
    return state_ == supervisorStateReadyToFly || state_ == supervisorStateFlying ||
           state_ == supervisorStateWarningLevelOut || state_ == supervisorStateLanded;
  }
  // supervisorAreMotorsAllowedToRun: those and Arming.
  bool motors_allowed() const { return state_ == supervisorStateArming || can_fly(); }
  bool is_flying() const { return is_flying_; }  // Flying or WarningLevelOut, at 25 Hz
  bool is_armed() const { return is_armed_; }
  bool is_tumbled() const { return is_tumbled_; }
  bool is_crashed() const { return is_crashed_; }  // the latched flag; recovery clears it
  bool is_locked() const { return state_ == supervisorStateLocked; }
  bool can_be_armed() const { return state_ == supervisorStatePreFlChecksPassed; }
  static constexpr bool kAutoArming = true;  // CONFIG_MOTORS_REQUIRE_ARMING unset (brushed)
  SupervisorState state() const { return state_; }
  SupervisorConditionBits conditions() const { return conditions_; }

  // supervisorRequestArming: true if the request is already met or was taken (arming only
  // in PreFlChecksPassed).
  bool request_arming(bool arm);
  // supervisorRequestCrashRecovery(true): clears the crash flag unless still tumbled.
  bool request_crash_recovery();
  // Port 9 / localization emergency stop: latched until reboot.
  void request_emergency_stop() { emergency_stop_requested_ = true; }
  void renew_emergency_stop_watchdog(std::uint32_t now_ms) {
    estop_watchdog_tick_ = now_ms == 0 ? 1 : now_ms;
  }

  // The bitfield, with the high-level commander's three bits supplied by the caller.
  std::uint16_t bitfield(bool hl_active, bool hl_finished, bool hl_disabled) const;
  void set_info(std::uint16_t v) { info_ = v; }
  void register_params(Registry& r);

  // The params of supervisor.c (real names, types and defaults).
  std::uint8_t paramEmergencyStop = 0;  // stabilizer.stop
  std::uint8_t infdmp = 0;              // supervisor.infdmp: console dump, cleared when done
  std::uint16_t prefltTimeout = 30000;  // ms armed in ReadyToFly before disarming
  std::uint16_t landedTimeout = 3000;   // ms in Landed before a reset
  std::uint8_t tmblChckEn = 1;          // tumble detection on/off
  std::uint16_t spinupTimeout = 2000;   // ms in Arming before it is aborted
  float crashDetectGs = 0;              // | |acc| - 1 g | beyond this is a crash; 0 = off
  float accNorm = 0;                    // supervisor.accNorm: |acc| (g)

 private:
  SupervisorConditionBits gather(const sensorData_t& sensors, const std::uint16_t motor_ratio[4],
                                 std::uint32_t idle_thrust, std::uint32_t setpoint_age_ms,
                                 std::uint32_t now);
  bool is_flying_check(const std::uint16_t motor_ratio[4], std::uint32_t idle_thrust,
                       std::uint32_t now);
  bool is_tumbled_check(const sensorData_t& sensors, std::uint32_t now);
  void post_transition(SupervisorState previous, std::uint32_t now);

  SupervisorState state_ = supervisorStateNotInitialized;
  SupervisorConditionBits conditions_ = 0;
  bool is_armed_ = false;
  bool is_crashed_ = false;
  bool is_flying_ = false;
  bool is_tumbled_ = false;
  bool emergency_stop_requested_ = false;
  // Times in ms of the stabilizer clock; 0 means "not yet", as the real ticks.
  std::uint32_t estop_watchdog_tick_ = 0;
  std::uint32_t initial_tumble_tick_ = 0;
  std::uint32_t latest_thrust_tick_ = 0;
  std::uint32_t latest_arming_tick_ = 0;
  std::uint32_t latest_landing_tick_ = 0;
  std::uint32_t arming_spinup_start_tick_ = 0;
  std::uint16_t info_ = 0;
};

}  // namespace crazysim::fw
