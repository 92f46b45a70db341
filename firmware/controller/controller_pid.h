// The default PID controller (controller_pid.c): position/velocity cascade at 100 Hz,
// attitude/rate cascade at 500 Hz, legacy control output.
#pragma once

#include "firmware/controller/attitude_pid.h"
#include "firmware/controller/controller.h"
#include "firmware/controller/position_pid.h"

namespace crazysim::fw {

class Registry;

class ControllerPid final : public Controller {
 public:
  void init() override;
  bool test() override { return true; }
  void update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
              const state_t* state, std::uint32_t tick) override;
  const char* name() const override { return "PID"; }

  void register_params(Registry& r);

  AttitudePid attitude;
  PositionPid position;

  // Logged as controller.*.
  attitude_t attitudeDesired;  // deg
  attitude_t rateDesired;      // deg/s
  float actuatorThrust = 0;    // PWM counts
  float cmd_thrust = 0, cmd_roll = 0, cmd_pitch = 0, cmd_yaw = 0;
  float r_roll = 0, r_pitch = 0, r_yaw = 0;  // rad/s, measured rates
  float accelz = 0;                          // g

 private:
  void reinitialize(const state_t* state);
  decltype(setpoint_t::mode) last_mode_{};
};

}  // namespace crazysim::fw
