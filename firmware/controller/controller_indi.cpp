#include "firmware/controller/controller_indi.h"

#include <cmath>

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kDt = 1.0f / kAttitudeRateHz;

float cap_angle_loop(float a) {  // the module's own capAngle (deg, loops)
  if (!std::isfinite(a)) return a;
  while (a > 180.0f) a -= 360.0f;
  while (a < -180.0f) a += 360.0f;
  return a;
}
}  // namespace

void ControllerIndi::init_filters() {
  const float tau = 1.0f / (2.0f * kPi * filt_cutoff);
  const float tau_r = 1.0f / (2.0f * kPi * filt_cutoff_r);
  const float tau_axis[3] = {tau, tau, tau_r};
  for (int k = 0; k < 3; ++k) {
    u[k].init_butterworth(tau_axis[k], kDt, 0.0f);
    rate[k].init_butterworth(tau_axis[k], kDt, 0.0f);
  }
}

void ControllerIndi::init() {
  // As the real init: the increments and the filters restart from zero; the desired
  // attitude, thrust and outer-loop state are module state that survives.
  angular_accel_ref = {};
  u_act_dyn = {};
  u_in = {};
  init_filters();
  attitude_pid_.init();
  position_pid_.init();
  position_indi.init();
}

void ControllerIndi::update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
                            const state_t* state, std::uint32_t tick) {
  control->controlMode = controlModeLegacy;
  const bool attitude_tick = rate_do_execute(kAttitudeRateHz, tick);

  if (attitude_tick) {
    if (setpoint->mode.yaw == modeVelocity) {
      // As the real one: the rate (deg/s) is added to the value kept from the previous
      // step, which is already in radians; the result is wrapped as degrees and
      // converted again (so a yaw rate setpoint barely moves the desired yaw).
      attitudeDesired.yaw += setpoint->attitudeRate.yaw * kDt;
      attitudeDesired.yaw = cap_angle_loop(attitudeDesired.yaw);
      attitudeDesired.yaw = radians(attitudeDesired.yaw);
    } else {
      // ENU degrees -> NED radians.
      attitudeDesired.yaw = -radians(cap_angle_loop(setpoint->attitude.yaw));
    }
  }

  if (!outerLoopActive && rate_do_execute(kPositionRateHz, tick)) {
    // The PID position loop writes degrees into the angles the inner loop reads as
    // radians, as on the real firmware.
    position_pid_.position_controller(&actuatorThrust, &attitudeDesired, setpoint, state);
  }

  if (attitude_tick) {
    if (outerLoopActive) position_indi.update(sensors, setpoint, state, &refOuterINDI);

    if (setpoint->mode.z == modeDisable) {
      actuatorThrust = setpoint->thrust;
    } else if (outerLoopActive) {
      actuatorThrust = refOuterINDI.z;
    }
    if (setpoint->mode.x == modeDisable) {
      attitudeDesired.roll = radians(setpoint->attitude.roll);
    } else if (outerLoopActive) {
      attitudeDesired.roll = refOuterINDI.x;
    }
    if (setpoint->mode.y == modeDisable) {
      attitudeDesired.pitch = radians(setpoint->attitude.pitch);
    } else if (outerLoopActive) {
      attitudeDesired.pitch = refOuterINDI.y;
    }

    // P on the attitude error -> desired rates (rad/s, NED).
    rateDesired.roll = err_p * (attitudeDesired.roll - radians(state->attitude.roll));
    rateDesired.pitch = err_q * (attitudeDesired.pitch - radians(state->attitude.pitch));
    rateDesired.yaw = err_r * (attitudeDesired.yaw - (-radians(state->attitude.yaw)));
    if (setpoint->mode.roll == modeVelocity) {
      rateDesired.roll = radians(setpoint->attitudeRate.roll);
      attitude_pid_.reset_roll_attitude(state->attitude.roll);
    }
    if (setpoint->mode.pitch == modeVelocity) {
      rateDesired.pitch = radians(setpoint->attitudeRate.pitch);
      attitude_pid_.reset_pitch_attitude(state->attitude.pitch);
    }

    // 1. Gyro in NED body axes (pitch rate measured nose-up positive, yaw down), filtered.
    body_rates.p = radians(sensors->gyro.x);
    body_rates.q = -radians(sensors->gyro.y);
    body_rates.r = -radians(sensors->gyro.z);
    rate[0].update(body_rates.p);
    rate[1].update(body_rates.q);
    rate[2].update(body_rates.r);

    // 2. Angular acceleration by finite difference of the filtered rates.
    for (int k = 0; k < 3; ++k) rate_d[k] = (rate[k].o[0] - rate[k].o[1]) * kAttitudeRateHz;

    // 3. The previous commands through the same filter.
    u[0].update(u_act_dyn.p);
    u[1].update(u_act_dyn.q);
    u[2].update(u_act_dyn.r);

    // 4. Rate error (unfiltered gyro) -> reference angular acceleration.
    angular_accel_ref.p = rate_p * (rateDesired.roll - body_rates.p);
    angular_accel_ref.q = rate_q * (rateDesired.pitch - body_rates.q);
    angular_accel_ref.r = rate_r * (rateDesired.yaw - body_rates.r);

    // 5. The increment: the acceleration still missing over the control effectiveness;
    // yaw adds the propellers' spin-up term g2 of the previous increment.
    du.p = 1.0f / g1.p * (angular_accel_ref.p - rate_d[0]);
    du.q = 1.0f / g1.q * (angular_accel_ref.q - rate_d[1]);
    du.r = 1.0f / (g1.r + g2) * (angular_accel_ref.r - rate_d[2] + g2 * du.r);

    // 6. Filtered previous command plus increment, bounded.
    u_in.p = constrain(u[0].o[0] + du.p, -bound_control_input, bound_control_input);
    u_in.q = constrain(u[1].o[0] + du.q, -bound_control_input, bound_control_input);
    u_in.r = constrain(u[2].o[0] + du.r, -bound_control_input, bound_control_input);

    // First-order actuator model of what the motors deliver.
    u_act_dyn.p = u_act_dyn.p + act_dyn.p * (u_in.p - u_act_dyn.p);
    u_act_dyn.q = u_act_dyn.q + act_dyn.q * (u_in.q - u_act_dyn.q);
    u_act_dyn.r = u_act_dyn.r + act_dyn.r * (u_in.r - u_act_dyn.r);
  }

  thrust = actuatorThrust;
  // Below the threshold the increments would wind up on the ground: cleared.
  if (thrust < thrust_threshold) {
    angular_accel_ref = {};
    u_act_dyn = {};
    u_in = {};
    if (thrust == 0) {
      attitude_pid_.reset_all(state->attitude.roll, state->attitude.pitch, state->attitude.yaw);
      position_pid_.reset_all(state->position.x, state->position.y, state->position.z);
      attitudeDesired.yaw = -state->attitude.yaw;  // degrees, as the real one writes it
    }
  }

  auto to_cmd = [](float v) {  // the real float -> int16 assignment (values are bounded)
    if (!std::isfinite(v)) return static_cast<std::int16_t>(0);
    return static_cast<std::int16_t>(constrain(v, -32768.0f, 32767.0f));
  };
  control->thrust = thrust;
  control->roll = to_cmd(u_in.p);
  control->pitch = to_cmd(u_in.q);
  control->yaw = to_cmd(u_in.r);
}

void ControllerIndi::register_params(Registry& r) {
  const char* g = "ctrlINDI";
  r.param_float(g, "thrust_threshold", &thrust_threshold);
  r.param_float(g, "bound_ctrl_input", &bound_control_input);
  r.param_float(g, "g1_p", &g1.p);
  r.param_float(g, "g1_q", &g1.q);
  r.param_float(g, "g1_r", &g1.r);
  r.param_float(g, "g2", &g2);
  r.param_float(g, "ref_err_p", &err_p);
  r.param_float(g, "ref_err_q", &err_q);
  r.param_float(g, "ref_err_r", &err_r);
  r.param_float(g, "ref_rate_p", &rate_p);
  r.param_float(g, "ref_rate_q", &rate_q);
  r.param_float(g, "ref_rate_r", &rate_r);
  r.param_float(g, "act_dyn_p", &act_dyn.p);
  r.param_float(g, "act_dyn_q", &act_dyn.q);
  r.param_float(g, "act_dyn_r", &act_dyn.r);
  r.param_float(g, "filt_cutoff", &filt_cutoff);
  r.param_float(g, "filt_cutoff_r", &filt_cutoff_r);
  r.param_u8(g, "outerLoopActive", &outerLoopActive);

  r.log_float(g, "cmd_thrust", &thrust);
  r.log_float(g, "cmd_roll", &u_in.p);
  r.log_float(g, "cmd_pitch", &u_in.q);
  r.log_float(g, "cmd_yaw", &u_in.r);
  // The real firmware logs the roll rate under all three names.
  r.log_float(g, "r_roll", &body_rates.p);
  r.log_float(g, "r_pitch", &body_rates.p);
  r.log_float(g, "r_yaw", &body_rates.p);
  r.log_float(g, "u_act_dyn_p", &u_act_dyn.p);
  r.log_float(g, "u_act_dyn_q", &u_act_dyn.q);
  r.log_float(g, "u_act_dyn_r", &u_act_dyn.r);
  r.log_float(g, "du_p", &du.p);
  r.log_float(g, "du_q", &du.q);
  r.log_float(g, "du_r", &du.r);
  r.log_float(g, "ang_accel_ref_p", &angular_accel_ref.p);
  r.log_float(g, "ang_accel_ref_q", &angular_accel_ref.q);
  r.log_float(g, "ang_accel_ref_r", &angular_accel_ref.r);
  r.log_float(g, "rate_d[0]", &rate_d[0]);
  r.log_float(g, "rate_d[1]", &rate_d[1]);
  r.log_float(g, "rate_d[2]", &rate_d[2]);
  r.log_float(g, "uf_p", &u[0].o[0]);
  r.log_float(g, "uf_q", &u[1].o[0]);
  r.log_float(g, "uf_r", &u[2].o[0]);
  r.log_float(g, "Omega_f_p", &rate[0].o[0]);
  r.log_float(g, "Omega_f_q", &rate[1].o[0]);
  r.log_float(g, "Omega_f_r", &rate[2].o[0]);
  r.log_float(g, "n_p", &attitudeDesired.roll);
  r.log_float(g, "n_q", &attitudeDesired.pitch);
  r.log_float(g, "n_r", &attitudeDesired.yaw);
  position_indi.register_params(r);
}

}  // namespace crazysim::fw
