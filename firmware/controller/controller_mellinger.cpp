#include "firmware/controller/controller_mellinger.h"

#include <cmath>

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kDt = 1.0f / kAttitudeRateHz;
}

void ControllerMellinger::init() {
  i_err_x = i_err_y = i_err_z = 0;
  i_error_m_x_ = i_error_m_y_ = i_error_m_z_ = 0;
  have_prev_ = false;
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

  // Desired force (N).
  Vec3 target;
  if (setpoint->mode.x == modeAbs) {
    target.x =
        mass * setpoint->acceleration.x + kp_xy * r_error.x + kd_xy * v_error.x + ki_xy * i_err_x;
    target.y =
        mass * setpoint->acceleration.y + kp_xy * r_error.y + kd_xy * v_error.y + ki_xy * i_err_y;
    target.z = mass * (setpoint->acceleration.z + kGravity) + kp_z * r_error.z + kd_z * v_error.z +
               ki_z * i_err_z;
  } else {
    target.x = -std::sin(radians(setpoint->attitude.pitch));
    target.y = -std::sin(radians(setpoint->attitude.roll));
    // Level-out after a timeout keeps z but drops the acceleration feed-forward.
    if (setpoint->mode.z == modeAbs) {
      target.z = mass * kGravity + kp_z * r_error.z + kd_z * v_error.z + ki_z * i_err_z;
    } else {
      target.z = 1;
    }
  }

  float desired_yaw = 0;  // deg
  if (setpoint->mode.yaw == modeVelocity) {
    desired_yaw = state->attitude.yaw + setpoint->attitudeRate.yaw * kDt;
  } else if (setpoint->mode.yaw == modeAbs) {
    desired_yaw = setpoint->attitude.yaw;
  } else if (setpoint->mode.quat == modeAbs) {
    const auto& sq = setpoint->attitudeQuaternion;
    desired_yaw = degrees(quat_to_rpy(sq.x, sq.y, sq.z, sq.w).z);
  }

  // Body rotation R (columns: body axes in the world).
  const float x = state->attitudeQuaternion.x, y = state->attitudeQuaternion.y,
              z = state->attitudeQuaternion.z, w = state->attitudeQuaternion.w;
  const float R[3][3] = {
      {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
      {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
      {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)},
  };
  const Vec3 z_axis{R[0][2], R[1][2], R[2][2]};
  const float current_thrust = dot(target, z_axis);

  const Vec3 zd = normalized(target);
  const Vec3 xc{std::cos(radians(desired_yaw)), std::sin(radians(desired_yaw)), 0};
  const Vec3 yd = normalized(cross(zd, xc));
  const Vec3 xd = cross(yd, zd);
  zdx = zd.x, zdy = zd.y, zdz = zd.z;
  const float Rd[3][3] = {{xd.x, yd.x, zd.x}, {xd.y, yd.y, zd.y}, {xd.z, yd.z, zd.z}};

  // eR = vee(Rd^T R - R^T Rd).
  float E[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      float a = 0, b = 0;
      for (int k = 0; k < 3; ++k) {
        a += Rd[k][i] * R[k][j];
        b += R[k][i] * Rd[k][j];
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
  float err_d_roll = 0, err_d_pitch = 0;
  if (have_prev_) {
    err_d_roll = ((sp_roll - prev_setpoint_omega_roll_) - (rate_roll - prev_omega_roll_)) / kDt;
    err_d_pitch =
        (-(sp_pitch - prev_setpoint_omega_pitch_) - (rate_pitch - prev_omega_pitch_)) / kDt;
  }
  prev_omega_roll_ = rate_roll;
  prev_omega_pitch_ = rate_pitch;
  prev_setpoint_omega_roll_ = sp_roll;
  prev_setpoint_omega_pitch_ = sp_pitch;
  have_prev_ = true;

  i_error_m_x_ = constrain(i_error_m_x_ - eR.x * kDt, -i_range_m_xy, i_range_m_xy);
  i_error_m_y_ = constrain(i_error_m_y_ - eR.y * kDt, -i_range_m_xy, i_range_m_xy);
  i_error_m_z_ = constrain(i_error_m_z_ - eR.z * kDt, -i_range_m_z, i_range_m_z);

  const float Mx = -kR_xy * eR.x + kw_xy * ew.x + ki_m_xy * i_error_m_x_ + kd_omega_rp * err_d_roll;
  const float My =
      -kR_xy * eR.y + kw_xy * ew.y + ki_m_xy * i_error_m_y_ + kd_omega_rp * err_d_pitch;
  const float Mz = -kR_z * eR.z + kw_z * ew.z + ki_m_z * i_error_m_z_;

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
