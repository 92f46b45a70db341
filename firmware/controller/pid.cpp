#include "firmware/controller/pid.h"

#include <cmath>

#include "firmware/math_util.h"

namespace crazysim::fw {

void pid_init(PidObject& pid, float desired, float kp, float ki, float kd, float kff, float dt,
              float sample_hz, float cutoff_hz, bool enable_d_filter) {
  pid.error = 0;
  pid.prevMeasured = 0;
  pid.integ = 0;
  pid.deriv = 0;
  pid.desired = desired;
  pid.kp = kp;
  pid.ki = ki;
  pid.kd = kd;
  pid.kff = kff;
  pid.iLimit = kDefaultPidIntegrationLimit;
  pid.outputLimit = kDefaultPidOutputLimit;
  pid.dt = dt;
  pid.enableDFilter = enable_d_filter;
  if (enable_d_filter) pid.dFilter.init(sample_hz, cutoff_hz);
}

void pid_reset(PidObject& pid, float actual) {
  pid.error = 0;
  pid.prevMeasured = actual;
  pid.integ = 0;
  pid.deriv = 0;
}

void pid_filter_reset(PidObject& pid, float sample_hz, float cutoff_hz, bool enable_d_filter) {
  pid.enableDFilter = enable_d_filter;
  if (enable_d_filter) pid.dFilter.init(sample_hz, cutoff_hz);
}

float pid_update_with_error(PidObject& pid, float error, float measured, bool is_yaw_angle) {
  float output = 0.0f;
  pid.error = error;
  if (is_yaw_angle) pid.error = cap_angle_deg(pid.error);

  pid.outP = pid.kp * pid.error;
  output += pid.outP;

  // Derivative on measurement: no kick when the setpoint jumps.
  float delta = -(measured - pid.prevMeasured);
  if (is_yaw_angle) delta = cap_angle_deg(delta);
  const float deriv = pid.dt > 0 ? delta / pid.dt : 0.0f;
  pid.deriv = pid.enableDFilter ? pid.dFilter.apply(deriv) : deriv;
  if (std::isnan(pid.deriv)) pid.deriv = 0;
  pid.outD = pid.kd * pid.deriv;
  output += pid.outD;

  pid.integ += pid.error * pid.dt;
  if (pid.iLimit != 0) pid.integ = constrain(pid.integ, -pid.iLimit, pid.iLimit);
  pid.outI = pid.ki * pid.integ;
  output += pid.outI;

  pid.outFF = pid.kff * pid.desired;
  output += pid.outFF;

  if (pid.outputLimit != 0) output = constrain(output, -pid.outputLimit, pid.outputLimit);

  pid.prevMeasured = measured;
  return output;
}

float pid_update(PidObject& pid, float measured, bool is_yaw_angle) {
  return pid_update_with_error(pid, pid.desired - measured, measured, is_yaw_angle);
}

}  // namespace crazysim::fw
