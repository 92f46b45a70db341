// Attitude and rate PID loops (attitude_pid_controller.c), both at 500 Hz, in degrees.
#pragma once

#include <cstdint>

#include "firmware/controller/pid.h"

namespace crazysim::fw {

class Registry;

class AttitudePid {
 public:
  AttitudePid();
  // Initialises the six PIDs from the current gains, dt = 1/500 s, once: later calls (a
  // controller switched in again) change nothing, as attitudeControllerInit's isInit.
  void init();
  // Attitude error (deg) -> desired rates (deg/s).
  void correct_attitude(float roll_actual, float pitch_actual, float yaw_actual, float roll_desired,
                        float pitch_desired, float yaw_desired, float* roll_rate_desired,
                        float* pitch_rate_desired, float* yaw_rate_desired);
  // Rate error (deg/s) -> int16 commands (saturated).
  void correct_rate(float roll_rate_actual, float pitch_rate_actual, float yaw_rate_actual,
                    float roll_rate_desired, float pitch_rate_desired, float yaw_rate_desired);
  void reset_roll_attitude(float roll_actual);
  void reset_pitch_attitude(float pitch_actual);
  void reset_all(float roll_actual, float pitch_actual, float yaw_actual);
  void actuator_output(std::int16_t* roll, std::int16_t* pitch, std::int16_t* yaw) const;
  float yaw_max_delta() const { return yawMaxDelta; }

  void register_params(Registry& r);

  // Gains and state, public for params, logs and tests (the real pidRoll, pidRollRate, ...).
  PidObject pidRollRate, pidPitchRate, pidYawRate;
  PidObject pidRoll, pidPitch, pidYaw;
  float yawMaxDelta = 0.0f;  // deg; 0 = no limit on the yaw setpoint lead
  std::int8_t attFiltEnable = 0;
  float attFiltCutoff = 15.0f;  // Hz
  std::int8_t rateFiltEnable = 0;
  float omxFiltCutoff = 30.0f, omyFiltCutoff = 30.0f, omzFiltCutoff = 30.0f;  // Hz

 private:
  bool initialised_ = false;
  std::int16_t rollOutput_ = 0, pitchOutput_ = 0, yawOutput_ = 0;
};

}  // namespace crazysim::fw
