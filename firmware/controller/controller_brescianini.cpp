#include "firmware/controller/controller_brescianini.h"

#include <cmath>

#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kArcMinute = kPi / 10800.0f;  // rad
constexpr int kUpdateRateHz = kRate100Hz;

Mat33 crazyflie_inertia() {
  Mat33 j;
  const float v[3][3] = {
      {16.6e-6f, 0.83e-6f, 0.72e-6f}, {0.83e-6f, 16.6e-6f, 1.8e-6f}, {0.72e-6f, 1.8e-6f, 29.3e-6f}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) j.m[r][c] = v[r][c];
  return j;
}
}  // namespace

ControllerBrescianini::ControllerBrescianini(float mass_kg)
    : inertia(crazyflie_inertia()), mass_kg_(mass_kg) {}

void ControllerBrescianini::register_params(Registry& r) {
  const char* g = "ctrlAtt";
  r.param_float(g, "tau_xy", &tau_xy);
  r.param_float(g, "zeta_xy", &zeta_xy);
  r.param_float(g, "tau_z", &tau_z);
  r.param_float(g, "zeta_z", &zeta_z);
  r.param_float(g, "tau_rp", &tau_rp);
  r.param_float(g, "mixing_factor", &mixing_factor);
  r.param_float(g, "coll_fairness", &thrust_reduction_fairness);
}

void ControllerBrescianini::update(control_t* control, setpoint_t* setpoint,
                                   const sensorData_t* sensors, const state_t* state,
                                   std::uint32_t tick) {
  const float omega[3] = {radians(sensors->gyro.x), radians(sensors->gyro.y),
                          radians(sensors->gyro.z)};

  if (rate_do_execute(kUpdateRateHz, tick)) {
    const Quat att{state->attitudeQuaternion.x, state->attitudeQuaternion.y,
                   state->attitudeQuaternion.z, state->attitudeQuaternion.w};
    const Quat att_inv = qinv(att);
    // The body z axis in the world (third column of R).
    const float R02 = 2 * att.x * att.z + 2 * att.w * att.y;
    const float R12 = 2 * att.y * att.z - 2 * att.w * att.x;
    const float R22 = att.w * att.w - att.x * att.x - att.y * att.y + att.z * att.z;

    const Vec3 pe{setpoint->position.x - state->position.x,
                  setpoint->position.y - state->position.y,
                  setpoint->position.z - state->position.z};
    const Vec3 ve{setpoint->velocity.x - state->velocity.x,
                  setpoint->velocity.y - state->velocity.y,
                  setpoint->velocity.z - state->velocity.z};

    // Linear control: a second-order response of time constant tau and damping zeta.
    Vec3 acc;
    acc.x =
        1.0f / tau_xy / tau_xy * pe.x + 2.0f * zeta_xy / tau_xy * ve.x + setpoint->acceleration.x;
    acc.x = constrain(acc.x, -coll_max, coll_max);
    acc.y =
        1.0f / tau_xy / tau_xy * pe.y + 2.0f * zeta_xy / tau_xy * ve.y + setpoint->acceleration.y;
    acc.y = constrain(acc.y, -coll_max, coll_max);
    acc.z = kGravity + 1.0f / tau_z / tau_z * pe.z + 2.0f * zeta_z / tau_z * ve.z +
            setpoint->acceleration.z;
    acc.z = constrain(acc.z, -coll_max, coll_max);

    // Thrust: past the collective limit, scale the request by r (a quadratic in r) so
    // that |(r x, r y, (r f + 1 - f) z + g)| = coll_max; fairness f = 0 keeps z whole.
    float coll = acc.z / R22;
    if (std::fabs(coll) > coll_max) {
      const float x = acc.x, y = acc.y, z = acc.z - kGravity, g = kGravity;
      const float f = constrain(thrust_reduction_fairness, 0, 1);
      float a = x * x + y * y + (z * f) * (z * f);
      if (a < 0) a = 0;
      const float b = 2 * z * f * ((1 - f) * z + g);
      float c = coll_max * coll_max - ((1 - f) * z + g) * ((1 - f) * z + g);
      if (c < 0) c = 0;
      float r = 0;
      if (std::fabs(a) >= 1e-6f) {
        r = constrain((-b + std::sqrt(b * b + 4.0f * a * c)) / (2.0f * a), 0, 1);
      }
      acc.x = r * x;
      acc.y = r * y;
      acc.z = (r * f + (1 - f)) * z + g;
    }
    coll = constrain(acc.z / R22, coll_min, coll_max);

    const Vec3 zI_des = normalized(acc);
    const Vec3 zI_cur = normalized(Vec3{R02, R12, R22});
    const Vec3 zI{0, 0, 1};

    // Reduced attitude error: the shortest tilt from the current to the desired thrust
    // direction (axis in the world frame, as the real one builds it).
    float alpha = std::acos(constrain(dot(zI_cur, zI_des), -1, 1));
    Vec3 axis = std::fabs(alpha) > kArcMinute ? normalized(cross(zI_cur, zI_des)) : Vec3{1, 1, 0};
    Quat err_reduced{std::sin(alpha / 2.0f) * axis.x, std::sin(alpha / 2.0f) * axis.y,
                     std::sin(alpha / 2.0f) * axis.z, std::cos(alpha / 2.0f)};
    if (std::cos(alpha / 2.0f) < 0) err_reduced = qneg(err_reduced);
    err_reduced = qnormalize(err_reduced);

    // Full attitude error: tilt from vertical to the desired thrust direction, then the
    // setpoint's yaw; the error from the current attitude, the shorter way.
    alpha = std::acos(constrain(dot(zI, zI_des), -1, 1));
    axis = std::fabs(alpha) > kArcMinute ? normalized(cross(zI, zI_des)) : Vec3{1, 1, 0};
    const Quat req_tilt{std::sin(alpha / 2.0f) * axis.x, std::sin(alpha / 2.0f) * axis.y,
                        std::sin(alpha / 2.0f) * axis.z, std::cos(alpha / 2.0f)};
    const float yaw_sp = radians(setpoint->attitude.yaw);
    const Quat req_yaw{0, 0, std::sin(yaw_sp / 2.0f), std::cos(yaw_sp / 2.0f)};
    Quat desired_full = qqmul(req_tilt, req_yaw);
    Quat err_full = qqmul(att_inv, desired_full);
    if (err_full.w < 0) {
      err_full = qneg(err_full);
      desired_full = qqmul(att, err_full);
    }
    err_full = qnormalize(err_full);

    // Mixing: 0 = reduced only (yaw free), 1 = full; between, part of the yaw rotation
    // that separates them.
    Quat err;
    if (mixing_factor <= 0) {
      err = err_reduced;
    } else if (mixing_factor >= 1) {
      err = err_full;
    } else {
      const Quat between = qnormalize(qqmul(qinv(err_reduced), err_full));
      const float a2 = 2.0f * std::acos(constrain(between.w, -1, 1));
      const Quat part{0, 0, std::sin(a2 * mixing_factor / 2.0f) * (between.z < 0 ? -1.0f : 1.0f),
                      std::cos(a2 * mixing_factor / 2.0f)};
      err = qnormalize(qqmul(err_reduced, part));
    }

    // Body-rate commands, turn-around heuristic, and a common scale to the rate limits.
    control_omega[0] = 2.0f / tau_rp * err.x;
    control_omega[1] = 2.0f / tau_rp * err.y;
    control_omega[2] = 2.0f / tau_rp * err.z + radians(setpoint->attitudeRate.yaw);
    const float limit[3] = {heuristic_rp, heuristic_rp, heuristic_yaw};
    const float max_rate[3] = {omega_rp_max, omega_rp_max, omega_yaw_max};
    for (int k = 0; k < 3; ++k) {
      if (control_omega[k] * omega[k] < 0 && std::fabs(omega[k]) > limit[k]) {
        control_omega[k] = max_rate[k] * (omega[k] < 0 ? -1.0f : 1.0f);
      }
    }
    float scaling = 1;
    for (int k = 0; k < 3; ++k)
      scaling = std::fmax(scaling, std::fabs(control_omega[k]) / max_rate[k]);
    for (float& w : control_omega) w /= scaling;
    control_thrust = coll;
  }

  if (setpoint->mode.z == modeDisable) {
    control->thrustSi = 0.0f;
    control->torqueX = control->torqueY = control->torqueZ = 0.0f;
  } else {
    const Vec3 rate_err{(control_omega[0] - omega[0]) / tau_rp_rate,
                        (control_omega[1] - omega[1]) / tau_rp_rate,
                        (control_omega[2] - omega[2]) / tau_yaw_rate};
    control_torque = mvmul(inertia, rate_err);
    control->thrustSi = control_thrust * mass_kg_;
    control->torqueX = control_torque.x;
    control->torqueY = control_torque.y;
    control->torqueZ = control_torque.z;
  }
  control->controlMode = controlModeForceTorque;
}

}  // namespace crazysim::fw
