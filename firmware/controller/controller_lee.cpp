#include "firmware/controller/controller_lee.h"

#include <cmath>

#include "firmware/math3d.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kDt = 1.0f / kAttitudeRateHz;
}  // namespace

void ControllerLee::reset() {
  i_error_pos = {};
  i_error_att = {};
}

void ControllerLee::update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
                           const state_t* state, std::uint32_t tick) {
  if (!rate_do_execute(kAttitudeRateHz, tick)) return;

  // The desired yaw (rad): a yaw rate moves it from the current heading.
  float desired_yaw = 0;
  if (setpoint->mode.yaw == modeVelocity) {
    desired_yaw = radians(state->attitude.yaw + setpoint->attitudeRate.yaw * kDt);
  } else if (setpoint->mode.yaw == modeAbs) {
    desired_yaw = radians(setpoint->attitude.yaw);
  } else if (setpoint->mode.quat == modeAbs) {
    const auto& sq = setpoint->attitudeQuaternion;
    rpy_des = quat2rpy({sq.x, sq.y, sq.z, sq.w});
    desired_yaw = rpy_des.z;
  }

  const Quat q{state->attitudeQuaternion.x, state->attitudeQuaternion.y,
               state->attitudeQuaternion.z, state->attitudeQuaternion.w};
  Mat33 Rd;
  if (setpoint->mode.x == modeAbs || setpoint->mode.y == modeAbs || setpoint->mode.z == modeAbs) {
    // Position loop: desired acceleration (gravity included) from clamped errors.
    const Vec3 pos_d{setpoint->position.x, setpoint->position.y, setpoint->position.z};
    const Vec3 vel_d{setpoint->velocity.x, setpoint->velocity.y, setpoint->velocity.z};
    const Vec3 acc_d{setpoint->acceleration.x, setpoint->acceleration.y,
                     setpoint->acceleration.z + kGravity};
    const Vec3 pos{state->position.x, state->position.y, state->position.z};
    const Vec3 vel{state->velocity.x, state->velocity.y, state->velocity.z};
    const Vec3 pos_e = vclampscl(pos_d - pos, -Kpos_P_limit, Kpos_P_limit);
    const Vec3 vel_e = vclampscl(vel_d - vel, -Kpos_D_limit, Kpos_D_limit);
    i_error_pos = i_error_pos + kDt * pos_e;
    p_error = pos_e;
    v_error = vel_e;
    const Vec3 F_d =
        acc_d + veltmul(Kpos_D, vel_e) + veltmul(Kpos_P, pos_e) + veltmul(Kpos_I, i_error_pos);

    // Collective thrust: the desired force along the current body z axis.
    const Mat33 R = quat2rotmat(q);
    control->thrustSi = mass * dot(F_d, mcolumn(R, 2));
    thrustSi = control->thrustSi;
    if (control->thrustSi < 0.01f) reset();  // on the ground: no integration

    // Desired rotation: body z along F_d, body x toward the desired yaw.
    Vec3 xdes{1, 0, 0}, ydes{0, 1, 0}, zdes{0, 0, 1};
    if (control->thrustSi > 0) zdes = normalized(F_d);
    const Vec3 xc{std::cos(desired_yaw), std::sin(desired_yaw), 0};
    const Vec3 zx = cross(zdes, xc);
    if (norm(zx) > 0) ydes = normalized(zx);
    xdes = cross(ydes, zdes);
    Rd = mcolumns(xdes, ydes, zdes);
  } else {
    if (setpoint->mode.z == modeDisable && setpoint->thrust < 1000) {
      control->controlMode = controlModeForceTorque;
      control->thrustSi = 0;
      control->torqueX = control->torqueY = control->torqueZ = 0;
      reset();
      return;
    }
    // Attitude mode: thrust from PWM counts, legacy pitch sign undone.
    control->thrustSi = setpoint->thrust / 65535.0f * max_thrust_n_;
    Rd = quat2rotmat(rpy2quat(
        {radians(setpoint->attitude.roll), -radians(setpoint->attitude.pitch), desired_yaw}));
  }
  R_des = Rd;

  // Attitude loop.
  rpy = quat2rpy(q);
  const Mat33 R = quat2rotmat(q);
  rpy_des = quat2rpy(mat2quat(Rd));

  // eR = vee(Rd^T R - R^T Rd) / 2.
  const Mat33 A = mmul(mtranspose(Rd), R);
  const Mat33 B = mmul(mtranspose(R), Rd);
  const Vec3 eR = 0.5f * Vec3{A.m[2][1] - B.m[2][1], A.m[0][2] - B.m[0][2], A.m[1][0] - B.m[1][0]};

  omega = {radians(sensors->gyro.x), radians(sensors->gyro.y), radians(sensors->gyro.z)};

  // Desired body rates: from the jerk (the angular velocity that turns the thrust
  // direction as the jerk asks) and the yaw rate.
  const Vec3 xdes = mcolumn(Rd, 0), ydes = mcolumn(Rd, 1), zdes = mcolumn(Rd, 2);
  Vec3 hw{};
  const Vec3 jerk{setpoint->jerk.x, setpoint->jerk.y, setpoint->jerk.z};
  if (control->thrustSi != 0) {
    hw = (mass / control->thrustSi) * (jerk - dot(zdes, jerk) * zdes);
  }
  const float desired_yaw_rate = radians(setpoint->attitudeRate.yaw) * zdes.z;
  const Vec3 omega_des{-dot(hw, ydes), dot(hw, xdes), desired_yaw_rate};
  omega_r = mvmul(mmul(mtranspose(R), Rd), omega_des);
  const Vec3 omega_error = omega - omega_r;

  i_error_att = i_error_att + kDt * eR;

  // M = -kR eR - kw ew - kI int(eR) + w x Jw.
  u = vneg(veltmul(KR, eR)) + vneg(veltmul(Komega, omega_error)) + vneg(veltmul(KI, i_error_att)) +
      cross(omega, veltmul(J, omega));

  control->controlMode = controlModeForceTorque;
  control->torqueX = u.x;
  control->torqueY = u.y;
  control->torqueZ = u.z;
}

void ControllerLee::register_params(Registry& r) {
  const char* g = "ctrlLee";
  r.param_float(g, "KR_x", &KR.x);
  r.param_float(g, "KR_y", &KR.y);
  r.param_float(g, "KR_z", &KR.z);
  r.param_float(g, "KI_x", &KI.x);
  r.param_float(g, "KI_y", &KI.y);
  r.param_float(g, "KI_z", &KI.z);
  r.param_float(g, "Kw_x", &Komega.x);
  r.param_float(g, "Kw_y", &Komega.y);
  r.param_float(g, "Kw_z", &Komega.z);
  r.param_float(g, "J_x", &J.x);
  r.param_float(g, "J_y", &J.y);
  r.param_float(g, "J_z", &J.z);
  r.param_float(g, "Kpos_Px", &Kpos_P.x);
  r.param_float(g, "Kpos_Py", &Kpos_P.y);
  r.param_float(g, "Kpos_Pz", &Kpos_P.z);
  r.param_float(g, "Kpos_P_limit", &Kpos_P_limit);
  r.param_float(g, "Kpos_Dx", &Kpos_D.x);
  r.param_float(g, "Kpos_Dy", &Kpos_D.y);
  r.param_float(g, "Kpos_Dz", &Kpos_D.z);
  r.param_float(g, "Kpos_D_limit", &Kpos_D_limit);
  r.param_float(g, "Kpos_Ix", &Kpos_I.x);
  r.param_float(g, "Kpos_Iy", &Kpos_I.y);
  r.param_float(g, "Kpos_Iz", &Kpos_I.z);
  r.param_float(g, "Kpos_I_limit", &Kpos_I_limit);
  r.param_float(g, "mass", &mass);

  r.log_float(g, "KR_x", &KR.x);
  r.log_float(g, "KR_y", &KR.y);
  r.log_float(g, "KR_z", &KR.z);
  r.log_float(g, "Kw_x", &Komega.x);
  r.log_float(g, "Kw_y", &Komega.y);
  r.log_float(g, "Kw_z", &Komega.z);
  r.log_float(g, "Kpos_Px", &Kpos_P.x);
  r.log_float(g, "Kpos_Py", &Kpos_P.y);
  r.log_float(g, "Kpos_Pz", &Kpos_P.z);
  r.log_float(g, "Kpos_Dx", &Kpos_D.x);
  r.log_float(g, "Kpos_Dy", &Kpos_D.y);
  r.log_float(g, "Kpos_Dz", &Kpos_D.z);
  r.log_float(g, "thrustSi", &thrustSi);
  r.log_float(g, "torquex", &u.x);
  r.log_float(g, "torquey", &u.y);
  r.log_float(g, "torquez", &u.z);
  r.log_float(g, "rpyx", &rpy.x);
  r.log_float(g, "rpyy", &rpy.y);
  r.log_float(g, "rpyz", &rpy.z);
  r.log_float(g, "rpydx", &rpy_des.x);
  r.log_float(g, "rpydy", &rpy_des.y);
  r.log_float(g, "rpydz", &rpy_des.z);
  r.log_float(g, "error_posx", &p_error.x);
  r.log_float(g, "error_posy", &p_error.y);
  r.log_float(g, "error_posz", &p_error.z);
  r.log_float(g, "error_velx", &v_error.x);
  r.log_float(g, "error_vely", &v_error.y);
  r.log_float(g, "error_velz", &v_error.z);
  r.log_float(g, "omegax", &omega.x);
  r.log_float(g, "omegay", &omega.y);
  r.log_float(g, "omegaz", &omega.z);
  r.log_float(g, "omegarx", &omega_r.x);
  r.log_float(g, "omegary", &omega_r.y);
  r.log_float(g, "omegarz", &omega_r.z);
}

}  // namespace crazysim::fw
