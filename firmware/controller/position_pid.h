// Position and velocity PID loops (position_controller_pid.c), 100 Hz, errors in the
// yaw-aligned body frame; output: desired roll/pitch (deg) and thrust (PWM counts).
#pragma once

#include <cstdint>

#include "firmware/controller/pid.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class Registry;

class PositionPid {
 public:
  PositionPid();
  // (Re)initialises the six PIDs from the current gains, dt = 1/100 s, D filter 20 Hz,
  // each keeping its desired value (positionControllerInit).
  void init();
  // Position -> velocity (a local: the setpoint is the caller's, as ctrltarget.* logs it)
  // -> attitude and thrust.
  void position_controller(float* thrust, attitude_t* attitude, const setpoint_t* setpoint,
                           const state_t* state);
  void velocity_controller(float* thrust, attitude_t* attitude, const Axis3f* setpoint_velocity,
                           const state_t* state);
  // positionControllerResetAllPID: the six PIDs' state (their D filters keep theirs).
  void reset_all(float x_actual, float y_actual, float z_actual);
  // positionControllerResetAllfilters: the six D filters set up afresh.
  void reset_filters();

  void register_params(Registry& r);

  PidObject pidX, pidY, pidZ;            // m -> m/s
  PidObject pidVX, pidVY, pidVZ;         // m/s -> deg, deg, thrust/1000
  std::uint16_t thrustBase = 36000;      // PWM counts, hover feed-forward
  std::uint16_t thrustMin = 20000;       // PWM counts
  float rLimit = 20.0f, pLimit = 20.0f;  // deg
  float rpLimitOverhead = 1.10f;
  float xVelMax = 1.0f, yVelMax = 1.0f, zVelMax = 1.0f;  // m/s
  float velMaxOverhead = 1.10f;
  float thrustScale = 1000.0f;
  std::uint8_t posFiltEnable = 1, velFiltEnable = 1;
  float posFiltCutoff = 20.0f, velFiltCutoff = 20.0f;  // Hz
  float posZFiltCutoff = 20.0f, velZFiltCutoff = 20.0f;

  // The state in the yaw-aligned body frame the x/y loops run in (posCtl.body*): position
  // (m) from the position loop, velocity (m/s) from the velocity loop.
  float bodyX = 0, bodyY = 0, bodyVX = 0, bodyVY = 0;
};

}  // namespace crazysim::fw
