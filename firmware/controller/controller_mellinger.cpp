#include "firmware/controller/controller_mellinger.h"

#include <cmath>

#include "firmware/math3d.h"
#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kDt = 1.0f / kAttitudeRateHz;
}

void ControllerMellinger::init() {
  // controllerMellingerReset: the integrals only. The D term's memory (prev_omega_*,
  // prev_setpoint_omega_*) is never cleared, as there: it starts at 0 with the drone.
  i_err_x = i_err_y = i_err_z = 0;
  i_error_m_x = i_error_m_y = i_error_m_z = 0;
}

void ControllerMellinger::update(control_t* control, setpoint_t* setpoint,
                                 const sensorData_t* sensors, const state_t* state,
                                 std::uint32_t tick) {
  control->controlMode = controlModeLegacy;
  if (!rate_do_execute(kAttitudeRateHz, tick)) return;

  const Vec3 r_error{setpoint->position.x - state->position.x,
                     setpoint->position.y - state->position.y,
                     setpoint->position.z - state->position.z};
  const Vec3 v_error{setpoint->velocity.x - state->velocity.x,
                     setpoint->velocity.y - state->velocity.y,
                     setpoint->velocity.z - state->velocity.z};
  i_err_z = constrain(i_err_z + r_error.z * kDt, -i_range_z, i_range_z);
  i_err_x = constrain(i_err_x + r_error.x * kDt, -i_range_xy, i_range_xy);
  i_err_y = constrain(i_err_y + r_error.y * kDt, -i_range_xy, i_range_xy);

  float desired_yaw = 0;  // deg
  if (setpoint->mode.yaw == modeVelocity) {
    desired_yaw = state->attitude.yaw + setpoint->attitudeRate.yaw * kDt;
  } else if (setpoint->mode.yaw == modeAbs) {
    desired_yaw = setpoint->attitude.yaw;
  } else if (setpoint->mode.quat == modeAbs) {
    const auto& sq = setpoint->attitudeQuaternion;
    desired_yaw = degrees(quat2rpy({sq.x, sq.y, sq.z, sq.w}).z);
  }

  // The body rotation (columns: the body axes in the world) and its z axis.
  const Quat q{state->attitudeQuaternion.x, state->attitudeQuaternion.y,
               state->attitudeQuaternion.z, state->attitudeQuaternion.w};
  const Mat33 R = quat2rotmat(q);
  const Vec3 z_axis = mcolumn(R, 2);

  // The desired axes: a unit vector divided as math3d's vnormalize (no zero check).
  auto unit = [](Vec3 v) { return (1.0f / norm(v)) * v; };
  // The body x axis of a yaw (deg) on a desired z axis.
  Vec3 xd, yd, zd;
  auto axes_from_yaw = [&](float yaw_deg) {
    const Vec3 xc{std::cos(radians(yaw_deg)), std::sin(radians(yaw_deg)), 0};
    yd = unit(cross(zd, xc));
    xd = cross(yd, zd);
  };
  float current_thrust = 0;  // N along the body z axis
  if (setpoint->mode.x == modeAbs) {
    // Full state: the force of the position PID with the acceleration feed-forward.
    const Vec3 target{
        mass * setpoint->acceleration.x + kp_xy * r_error.x + kd_xy * v_error.x + ki_xy * i_err_x,
        mass * setpoint->acceleration.y + kp_xy * r_error.y + kd_xy * v_error.y + ki_xy * i_err_y,
        mass * (setpoint->acceleration.z + kGravity) + kp_z * r_error.z + kd_z * v_error.z +
            ki_z * i_err_z};
    current_thrust = dot(target, z_axis);
    zd = unit(target);
    axes_from_yaw(desired_yaw);
  } else if (setpoint->mode.pitch == modeAbs && setpoint->mode.roll == modeAbs &&
             setpoint->mode.z == modeDisable) {
    // Manual flight: the desired rotation is the setpoint's roll, pitch (legacy sign) and
    // yaw; the thrust is the setpoint's.
    const Mat33 Rc =
        quat2rotmat(rpy2quat({radians(setpoint->attitude.roll), -radians(setpoint->attitude.pitch),
                              radians(desired_yaw)}));
    xd = mcolumn(Rc, 0);
    yd = mcolumn(Rc, 1);
    zd = mcolumn(Rc, 2);
  } else {
    // Any other combination (velocity, altitude-hold, rate setpoints): level hover at the
    // setpoint's z, heading kept at the current yaw.
    const Vec3 target{0, 0, mass * kGravity + kp_z * r_error.z + kd_z * v_error.z + ki_z * i_err_z};
    zd = unit(target);
    axes_from_yaw(state->attitude.yaw);
    current_thrust = dot(target, z_axis);
  }
  zdx = zd.x, zdy = zd.y, zdz = zd.z;
  const float Rd[3][3] = {{xd.x, yd.x, zd.x}, {xd.y, yd.y, zd.y}, {xd.z, yd.z, zd.z}};

  // eR = vee(Rd^T R - R^T Rd).
  float E[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      float a = 0, b = 0;
      for (int k = 0; k < 3; ++k) {
        a += Rd[k][i] * R.m[k][j];
        b += R.m[k][i] * Rd[k][j];
      }
      E[i][j] = a - b;
    }
  }
  // The pitch component in the legacy sign (positive = nose up).
  const Vec3 eR{E[2][1], -E[0][2], E[1][0]};

  // Angular velocity error in the legacy frame (pitch rate = -gyro.y).
  const float rate_roll = radians(sensors->gyro.x);
  const float rate_pitch = -radians(sensors->gyro.y);
  const float rate_yaw = radians(sensors->gyro.z);
  const float sp_roll = radians(setpoint->attitudeRate.roll);
  const float sp_pitch = radians(setpoint->attitudeRate.pitch);
  const Vec3 ew{sp_roll - rate_roll, -sp_pitch - rate_pitch,
                radians(setpoint->attitudeRate.yaw) - rate_yaw};
  // The D term against the previous run (0 before the first: no warm-up tick).
  const float err_d_roll =
      ((sp_roll - prev_setpoint_omega_roll) - (rate_roll - prev_omega_roll)) / kDt;
  const float err_d_pitch =
      (-(sp_pitch - prev_setpoint_omega_pitch) - (rate_pitch - prev_omega_pitch)) / kDt;
  prev_omega_roll = rate_roll;
  prev_omega_pitch = rate_pitch;
  prev_setpoint_omega_roll = sp_roll;
  prev_setpoint_omega_pitch = sp_pitch;

  i_error_m_x = constrain(i_error_m_x - eR.x * kDt, -i_range_m_xy, i_range_m_xy);
  i_error_m_y = constrain(i_error_m_y - eR.y * kDt, -i_range_m_xy, i_range_m_xy);
  i_error_m_z = constrain(i_error_m_z - eR.z * kDt, -i_range_m_z, i_range_m_z);

  const float Mx = -kR_xy * eR.x + kw_xy * ew.x + ki_m_xy * i_error_m_x + kd_omega_rp * err_d_roll;
  const float My = -kR_xy * eR.y + kw_xy * ew.y + ki_m_xy * i_error_m_y + kd_omega_rp * err_d_pitch;
  const float Mz = -kR_z * eR.z + kw_z * ew.z + ki_m_z * i_error_m_z;

  control->thrust =
      setpoint->mode.z == modeDisable ? setpoint->thrust : massThrust * current_thrust;
  if (!std::isfinite(control->thrust)) control->thrust = 0;
  cmd_thrust = control->thrust;
  r_roll = rate_roll;
  r_pitch = rate_pitch;
  r_yaw = rate_yaw;
  accelz = sensors->acc.z;

  auto clamp16 = [](float v) {
    if (!std::isfinite(v)) return static_cast<std::int16_t>(0);
    return static_cast<std::int16_t>(constrain(v, -32000.0f, 32000.0f));
  };
  if (control->thrust > 0) {
    control->roll = clamp16(Mx);
    control->pitch = clamp16(My);
    control->yaw = clamp16(-Mz);
  } else {
    control->roll = control->pitch = control->yaw = 0;
    init();
  }
  cmd_roll = control->roll;
  cmd_pitch = control->pitch;
  cmd_yaw = control->yaw;
}

void ControllerMellinger::register_params(Registry& r) {
  const char* g = "ctrlMel";
  r.param_float(g, "kp_xy", &kp_xy, kParamCore | kParamPersistent);
  r.param_float(g, "kd_xy", &kd_xy, kParamCore | kParamPersistent);
  r.param_float(g, "ki_xy", &ki_xy, kParamCore | kParamPersistent);
  r.param_float(g, "i_range_xy", &i_range_xy, kParamPersistent);
  r.param_float(g, "kp_z", &kp_z, kParamCore | kParamPersistent);
  r.param_float(g, "kd_z", &kd_z, kParamCore | kParamPersistent);
  r.param_float(g, "ki_z", &ki_z, kParamCore | kParamPersistent);
  r.param_float(g, "i_range_z", &i_range_z, kParamPersistent);
  r.param_float(g, "mass", &mass, kParamCore | kParamPersistent);
  r.param_float(g, "massThrust", &massThrust, kParamCore | kParamPersistent);
  r.param_float(g, "kR_xy", &kR_xy, kParamCore | kParamPersistent);
  r.param_float(g, "kR_z", &kR_z, kParamCore | kParamPersistent);
  r.param_float(g, "kw_xy", &kw_xy, kParamCore | kParamPersistent);
  r.param_float(g, "kw_z", &kw_z, kParamCore | kParamPersistent);
  r.param_float(g, "ki_m_xy", &ki_m_xy, kParamCore | kParamPersistent);
  r.param_float(g, "ki_m_z", &ki_m_z, kParamCore | kParamPersistent);
  r.param_float(g, "kd_omega_rp", &kd_omega_rp, kParamCore | kParamPersistent);
  r.param_float(g, "i_range_m_xy", &i_range_m_xy, kParamPersistent);
  r.param_float(g, "i_range_m_z", &i_range_m_z, kParamPersistent);
  r.log_float(g, "cmd_thrust", &cmd_thrust);
  r.log_float(g, "cmd_roll", &cmd_roll);
  r.log_float(g, "cmd_pitch", &cmd_pitch);
  r.log_float(g, "cmd_yaw", &cmd_yaw);
  r.log_float(g, "r_roll", &r_roll);
  r.log_float(g, "r_pitch", &r_pitch);
  r.log_float(g, "r_yaw", &r_yaw);
  r.log_float(g, "accelz", &accelz);
  r.log_float(g, "zdx", &zdx);
  r.log_float(g, "zdy", &zdy);
  r.log_float(g, "zdz", &zdz);
  r.log_float(g, "i_err_x", &i_err_x);
  r.log_float(g, "i_err_y", &i_err_y);
  r.log_float(g, "i_err_z", &i_err_z);
}

}  // namespace crazysim::fw
