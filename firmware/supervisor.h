// The supervisor (supervisor.c, supervisor_state_machine.c) at 25 Hz: arming (auto-arm),
// can-fly, flying, tumble detection on the raw accelerometer, the Crashed state and its
// recovery, the commander watchdog (500 ms level-out, 2 s free fall then Locked),
// emergency stop and its watchdog. Decides whether the motors may run.
#pragma once

#include <cstdint>

#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class Registry;

enum SupervisorState : std::uint8_t {
  supervisorStatePreFlChecksNotPassed = 0,
  supervisorStatePreFlChecksPassed,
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

// Bits of the state bitfield (supervisor.info, port 9 command 0x0C), as cflib reads them.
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
};

constexpr std::uint32_t kSupervisorIsFlyingTimeoutMs = 2000;
constexpr std::uint32_t kSupervisorLandedTimeoutMs = 3000;
constexpr std::uint32_t kTumbleTimeoutMs = 1000;    // acc z < 0.5 g
constexpr std::uint32_t kTumbleUpsideDownMs = 100;  // acc z < -0.2 g
constexpr std::uint32_t kEmergencyStopWatchdogMs = 1000;

class Supervisor {
 public:
  // One call per 1 kHz tick; the state machine runs on the 25 Hz ticks.
  // `motor_pwm`: last tick's outputs; `inactivity_ms`: age of the active setpoint.
  void update(const sensorData_t& sensors, const std::uint16_t motor_pwm[4],
              std::uint32_t idle_thrust, std::uint32_t inactivity_ms, std::uint32_t now_ms,
              std::uint32_t tick);
  // Replaces the setpoint when the state demands it (stop, level-out).
  void override_setpoint(setpoint_t* setpoint) const;

  bool can_fly() const { return can_fly_; }
  bool motors_allowed() const;
  bool is_flying() const { return is_flying_; }
  bool is_armed() const { return is_armed_; }
  bool is_tumbled() const { return is_tumbled_; }
  bool is_crashed() const { return state_ == supervisorStateCrashed; }
  bool is_locked() const { return state_ == supervisorStateLocked; }
  bool can_be_armed() const;
  SupervisorState state() const { return state_; }

  // Requests (CRTP port 9, platform port 13, localization emergency stop).
  // Returns whether the request was accepted.
  bool request_arming(bool arm);
  bool request_crash_recovery();
  void request_emergency_stop() { emergency_stop_ = true; }
  void renew_emergency_stop_watchdog(std::uint32_t now_ms);

  // The bitfield, with the high-level commander's three bits supplied by the caller.
  std::uint16_t bitfield(bool hl_active, bool hl_finished, bool hl_disabled) const;
  void set_info(std::uint16_t v) { info_ = v; }
  void register_params(Registry& r);

  // The params of supervisor.c (real names, types and defaults).
  std::uint8_t infdmp = 0;              // supervisor.infdmp: console dump (inert here)
  std::uint16_t prefltTimeout = 30000;  // ms in ReadyToFly before a reset (re-arm)
  std::uint16_t landedTimeout = 3000;   // ms in Landed before a reset
  std::uint8_t tmblChckEn = 1;          // tumble detection on/off
  std::uint16_t spinupTimeout = 2000;   // ms (brushless arming spin-up; inert: brushed)
  float crashDetectGs = 0;              // |acc| - 1 g beyond this is a crash; 0 = off
  float accNorm = 0;                    // supervisor.accNorm: |acc| (g)

 private:
  void transition(std::uint32_t inactivity_ms, std::uint32_t now_ms);
  void enter(SupervisorState s, std::uint32_t now_ms);

  SupervisorState state_ = supervisorStatePreFlChecksNotPassed;
  bool is_armed_ = true;  // auto-arming platform: armed at boot
  bool auto_arm_ = true;
  bool can_fly_ = false;
  bool is_flying_ = false;
  bool ever_flew_ = false;
  bool is_tumbled_ = false;
  bool emergency_stop_ = false;
  bool recovery_requested_ = false;
  bool estop_watchdog_armed_ = false;
  std::uint32_t estop_watchdog_ms_ = 0;
  std::uint32_t last_flying_ms_ = 0;
  std::uint32_t below_half_since_ms_ = 0;
  std::uint32_t upside_down_since_ms_ = 0;
  bool below_half_ = false, upside_down_ = false;
  std::uint32_t state_since_ms_ = 0;
  bool crash_by_acc_ = false;
  std::uint16_t info_ = 0;
};

}  // namespace crazysim::fw
