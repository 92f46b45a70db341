// The supervisor (supervisor.c, supervisor_state_machine.c): can-fly, flying, arming,
// the state machine that allows or stops the motors. Runs at 25 Hz.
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

class Supervisor {
 public:
  // Runs the state machine on 25 Hz ticks; `motor_pwm` are the last tick's outputs.
  void update(const sensorData_t& sensors, const std::uint16_t motor_pwm[4],
              std::uint32_t idle_thrust, std::uint32_t tick);
  // Replaces the setpoint when the state demands it (stopped motors, level-out).
  void override_setpoint(setpoint_t* setpoint) const;
  bool can_fly() const { return can_fly_; }
  bool motors_allowed() const;
  bool is_flying() const { return is_flying_; }
  bool is_armed() const { return is_armed_; }
  SupervisorState state() const { return state_; }
  void register_params(Registry& r);

  std::uint16_t info_bitfield = 0;  // supervisor.info

 private:
  void transition(std::uint32_t tick);
  SupervisorState state_ = supervisorStatePreFlChecksNotPassed;
  bool is_armed_ = true;  // auto-arming platform
  bool can_fly_ = false;
  bool is_flying_ = false;
  std::uint32_t last_flying_tick_ = 0;
  bool ever_flew_ = false;
};

}  // namespace crazysim::fw
