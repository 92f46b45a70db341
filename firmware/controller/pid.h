// The firmware's PID core (pid.c): derivative on measurement, clamped integral,
// optional output clamp, optional 2nd-order low-pass on the D term.
#pragma once

#include "firmware/filter.h"

namespace crazysim::fw {

constexpr float kDefaultPidIntegrationLimit = 5000.0f;
constexpr float kDefaultPidOutputLimit = 0.0f;  // 0 = no output clamp

struct PidObject {
  float desired = 0;
  float error = 0;
  float prevMeasured = 0;
  float integ = 0;
  float deriv = 0;
  float kp = 0, ki = 0, kd = 0, kff = 0;
  float outP = 0, outI = 0, outD = 0, outFF = 0;
  float iLimit = kDefaultPidIntegrationLimit;  // limit of integ (before ki)
  float outputLimit = kDefaultPidOutputLimit;  // 0 = none
  float dt = 0;                                // s
  Lpf2p dFilter;
  bool enableDFilter = false;
};

// Sets gains, dt and the D filter; clears the state.
void pid_init(PidObject& pid, float desired, float kp, float ki, float kd, float kff, float dt,
              float sample_hz, float cutoff_hz, bool enable_d_filter);
// Clears error, integral and derivative; remembers `actual` as the last measurement. The
// D filter keeps its history (pidReset).
void pid_reset(PidObject& pid, float actual);
// filterReset: the D filter switched on or off and, when on, set up afresh (its history
// cleared) for `cutoff_hz` at `sample_hz`.
void pid_filter_reset(PidObject& pid, float sample_hz, float cutoff_hz, bool enable_d_filter);
// One update: error = desired - measured (wrapped to +-180 for a yaw angle).
float pid_update(PidObject& pid, float measured, bool is_yaw_angle);
// As pid_update, but with an error set by the caller (pidSetError).
float pid_update_with_error(PidObject& pid, float error, float measured, bool is_yaw_angle);

}  // namespace crazysim::fw
