// The INDI controller (controller_indi.c, stabilizer.controller = 3): incremental nonlinear
// dynamic inversion of the attitude (Smeur et al., JGCD 2016) at 500 Hz, fed by the INDI
// outer loop (position_indi.h) or, with ctrlINDI.outerLoopActive = 0, by the PID position
// loop at 100 Hz. Works in NED; legacy output (PWM-count thrust, int16 commands).
#pragma once

#include "firmware/controller/attitude_pid.h"
#include "firmware/controller/controller.h"
#include "firmware/controller/position_indi.h"
#include "firmware/controller/position_pid.h"
#include "firmware/filter.h"

namespace crazysim::fw {

class Registry;

class ControllerIndi final : public Controller {
 public:
  // The PID attitude and position modules are shared with the PID controller, as in the
  // real firmware (INDI's init re-initialises them, its zero-thrust path resets them).
  ControllerIndi(AttitudePid& attitude_pid, PositionPid& position_pid)
      : attitude_pid_(attitude_pid), position_pid_(position_pid) {}

  void init() override;
  bool test() override { return true; }  // attitudeControllerTest
  void update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
              const state_t* state, std::uint32_t tick) override;
  const char* name() const override { return "INDI"; }
  void register_params(Registry& r);

  struct Rates {
    float p = 0, q = 0, r = 0;  // rad/s (or their commands), NED body axes
  };

  // ctrlINDI params.
  float thrust_threshold = 300.0f;                       // PWM counts
  float bound_control_input = 32000.0f;                  // command units
  Rates g1{0.0066146f, 0.0052125f, 0.001497f};           // control effectiveness
  float g2 = 0.000043475f;                               // yaw: propeller spin-up effectiveness
  float err_p = 5.0f, err_q = 5.0f, err_r = 5.0f;        // attitude error -> rate, 1/s
  float rate_p = 24.0f, rate_q = 24.0f, rate_r = 24.0f;  // rate error -> acceleration
  Rates act_dyn{0.03149f, 0.03149f, 0.03149f};           // first-order actuator model
  float filt_cutoff = 8.0f, filt_cutoff_r = 8.0f;        // Hz
  std::uint8_t outerLoopActive = 1;

  // The real IndiVariables and module statics (logged).
  float thrust = 0;
  Rates angular_accel_ref, du, u_in, u_act_dyn;
  float rate_d[3] = {0, 0, 0};
  SecondOrderLowPass u[3], rate[3];
  Rates body_rates;
  attitude_t attitudeDesired;  // rad (roll, pitch; yaw NED), see update()
  attitude_t rateDesired;      // rad/s
  float actuatorThrust = 0;    // PWM counts
  PositionIndi::Vectr refOuterINDI;
  PositionIndi position_indi;

 private:
  void init_filters();
  AttitudePid& attitude_pid_;
  PositionPid& position_pid_;
};

}  // namespace crazysim::fw
