#include "firmware/controller/position_indi.h"

#include <cmath>

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kMinThrust = 0.0f;      // PWM counts (MIN_THRUST of the INDI header)
constexpr float kMaxThrust = 60000.0f;  // PWM counts (MAX_THRUST)
constexpr float kG = 9.81f;             // the module's own gravity constant
}  // namespace

void PositionIndi::init() {
  const float tau = 1.0f / (2.0f * kPi * filt_cutoff);
  const float sample_time = 1.0f / kAttitudeRateHz;
  for (int k = 0; k < 3; ++k) {
    ddxi[k].init_butterworth(tau, sample_time, 0.0f);
    ang[k].init_butterworth(tau, sample_time, 0.0f);
    thr[k].init_butterworth(tau, sample_time, 0.0f);
  }
}

void PositionIndi::update(const sensorData_t* sensors, const setpoint_t* setpoint,
                          const state_t* state, Vectr* ref) {
  // ENU estimate -> NED.
  posS_x_ = state->position.x;
  posS_y_ = -state->position.y;
  posS_z_ = -state->position.z;
  velS_x = state->velocity.x;
  velS_y = -state->velocity.y;
  velS_z = -state->velocity.z;

  // The velocity setpoint, replaced per axis by a P loop on position in absolute mode.
  velocityRef.x = setpoint->velocity.x;
  velocityRef.y = -setpoint->velocity.y;
  velocityRef.z = -setpoint->velocity.z;
  if (setpoint->mode.x == modeAbs) {
    positionRef.x = setpoint->position.x;
    velocityRef.x = K_xi_x * (positionRef.x - posS_x_);
  }
  if (setpoint->mode.y == modeAbs) {
    positionRef.y = -setpoint->position.y;
    velocityRef.y = K_xi_y * (positionRef.y - posS_y_);
  }
  if (setpoint->mode.z == modeAbs) {
    positionRef.z = -setpoint->position.z;
    velocityRef.z = K_xi_z * (positionRef.z - posS_z_);
  }

  // Velocity P loop -> acceleration reference (NED, m/s^2).
  linear_accel_ref.x = K_dxi_x * (velocityRef.x - velS_x);
  linear_accel_ref.y = K_dxi_y * (velocityRef.y - velS_y);
  linear_accel_ref.z = K_dxi_z * (velocityRef.z - velS_z);

  // Measured specific force, body frame turned to the NED-style body axes, filtered.
  linear_accel_s.x = sensors->acc.x * kG;
  linear_accel_s.y = -sensors->acc.y * kG;
  linear_accel_s.z = -sensors->acc.z * kG;
  linear_accel_f.x = ddxi[0].update(linear_accel_s.x);
  linear_accel_f.y = ddxi[1].update(linear_accel_s.y);
  linear_accel_f.z = ddxi[2].update(linear_accel_s.z);

  // Estimated attitude (rad; yaw negated to NED), filtered the same way.
  attitude_s.phi = radians(state->attitude.roll);
  attitude_s.theta = radians(state->attitude.pitch);
  attitude_s.psi = -radians(state->attitude.yaw);
  attitude_f.phi = ang[0].update(attitude_s.phi);
  attitude_f.theta = ang[1].update(attitude_s.theta);
  attitude_f.psi = ang[2].update(attitude_s.psi);

  const float sphi = std::sin(attitude_f.phi), cphi = std::cos(attitude_f.phi);
  const float sth = std::sin(attitude_f.theta), cth = std::cos(attitude_f.theta);
  const float spsi = std::sin(attitude_f.psi), cpsi = std::cos(attitude_f.psi);

  // Body -> NED rotation of the filtered attitude (ZYX), applied to the filtered specific
  // force; gravity added back on z.
  const float M[3][3] = {
      {cth * cpsi, sphi * sth * cpsi - cphi * spsi, cphi * sth * cpsi + sphi * spsi},
      {cth * spsi, sphi * sth * spsi + cphi * cpsi, cphi * sth * spsi - sphi * cpsi},
      {-sth, sphi * cth, cphi * cth},
  };
  const float af[3] = {linear_accel_f.x, linear_accel_f.y, linear_accel_f.z};
  float aft[3];
  for (int r = 0; r < 3; ++r) aft[r] = M[r][0] * af[0] + M[r][1] * af[1] + M[r][2] * af[2];
  linear_accel_ft.x = aft[0];
  linear_accel_ft.y = aft[1];
  linear_accel_ft.z = aft[2] + kG;

  linear_accel_err.x = linear_accel_ref.x - linear_accel_ft.x;
  linear_accel_err.y = linear_accel_ref.y - linear_accel_ft.y;
  linear_accel_err.z = linear_accel_ref.z - linear_accel_ft.z;

  // G: the change of NED acceleration per change of roll, pitch and specific thrust
  // (columns), with the real module's signs (thrust along -z, psi negated as above).
  float G[3][3];
  G[0][0] = (cphi * spsi - sphi * sth * cpsi) * (-kG);
  G[0][1] = (cphi * cth * cpsi) * (-kG);
  G[0][2] = sphi * spsi + cphi * sth * cpsi;
  G[1][0] = (-cphi * cpsi - sphi * sth * spsi) * (-kG);
  G[1][1] = (cphi * cth * spsi) * (-kG);
  G[1][2] = -sphi * cpsi + cphi * sth * spsi;
  G[2][0] = (-sphi * cth) * (-kG);
  G[2][1] = (-cphi * sth) * (-kG);
  G[2][2] = cphi * cth;

  // Moore-Penrose inverse (G^T G)^-1 G^T, the 3x3 inverse by cofactors.
  float A[3][3];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      A[r][c] = G[0][r] * G[0][c] + G[1][r] * G[1][c] + G[2][r] * G[2][c];
    }
  }
  const float det =
      (A[0][0] * A[1][1] * A[2][2] + A[0][1] * A[1][2] * A[2][0] + A[1][0] * A[2][1] * A[0][2]) -
      (A[0][2] * A[1][1] * A[2][0] + A[0][0] * A[2][1] * A[1][2] + A[0][1] * A[1][0] * A[2][2]);
  float Ai[3][3];
  Ai[0][0] = (A[1][1] * A[2][2] - A[1][2] * A[2][1]) / det;
  Ai[0][1] = (A[0][2] * A[2][1] - A[0][1] * A[2][2]) / det;
  Ai[0][2] = (A[0][1] * A[1][2] - A[0][2] * A[1][1]) / det;
  Ai[1][0] = (A[1][2] * A[2][0] - A[1][0] * A[2][2]) / det;
  Ai[1][1] = (A[0][0] * A[2][2] - A[0][2] * A[2][0]) / det;
  Ai[1][2] = (A[0][2] * A[1][0] - A[0][0] * A[1][2]) / det;
  Ai[2][0] = (A[1][0] * A[2][1] - A[1][1] * A[2][0]) / det;
  Ai[2][1] = (A[0][1] * A[2][0] - A[0][0] * A[2][1]) / det;
  Ai[2][2] = (A[0][0] * A[1][1] - A[0][1] * A[1][0]) / det;
  float Gi[3][3];  // Gi = Ai G^T
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      Gi[r][c] = Ai[r][0] * G[c][0] + Ai[r][1] * G[c][1] + Ai[r][2] * G[c][2];
    }
  }
  const float e[3] = {linear_accel_err.x, linear_accel_err.y, linear_accel_err.z};
  phi_tilde = Gi[0][0] * e[0] + Gi[0][1] * e[1] + Gi[0][2] * e[2];
  theta_tilde = Gi[1][0] * e[0] + Gi[1][1] * e[1] + Gi[1][2] * e[2];
  // The thrust increment is negated: motors take positive commands.
  T_tilde = -(Gi[2][0] * e[0] + Gi[2][1] * e[1] + Gi[2][2] * e[2]) / K_thr;

  // The previous thrust command through the same filter and the actuator model.
  T_inner_f = thr[0].update(T_incremented);
  T_inner = T_inner + act_dyn_posINDI * (T_inner_f - T_inner);
  T_incremented = T_tilde + T_inner;

  attitude_c.phi = attitude_f.phi + phi_tilde;
  attitude_c.theta = attitude_f.theta + theta_tilde;

  T_incremented = constrain(T_incremented, kMinThrust, kMaxThrust);
  attitude_c.phi = constrain(attitude_c.phi, -radians(pq_clamp), radians(pq_clamp));
  attitude_c.theta = constrain(attitude_c.theta, -radians(pq_clamp), radians(pq_clamp));

  ref->x = attitude_c.phi;
  ref->y = attitude_c.theta;
  ref->z = T_incremented;
}

void PositionIndi::register_params(Registry& r) {
  const char* g = "posCtrlIndi";
  r.param_float(g, "K_xi_x", &K_xi_x);
  r.param_float(g, "K_xi_y", &K_xi_y);
  r.param_float(g, "K_xi_z", &K_xi_z);
  r.param_float(g, "K_dxi_x", &K_dxi_x);
  r.param_float(g, "K_dxi_y", &K_dxi_y);
  r.param_float(g, "K_dxi_z", &K_dxi_z);
  r.param_float(g, "pq_clamping", &pq_clamp);

  r.log_float(g, "posRef_x", &positionRef.x);
  r.log_float(g, "posRef_y", &positionRef.y);
  r.log_float(g, "posRef_z", &positionRef.z);
  r.log_float(g, "velS_x", &velS_x);
  r.log_float(g, "velS_y", &velS_y);
  r.log_float(g, "velS_z", &velS_z);
  r.log_float(g, "velRef_x", &velocityRef.x);
  r.log_float(g, "velRef_y", &velocityRef.y);
  r.log_float(g, "velRef_z", &velocityRef.z);
  r.log_float(g, "angS_roll", &attitude_s.phi);
  r.log_float(g, "angS_pitch", &attitude_s.theta);
  r.log_float(g, "angS_yaw", &attitude_s.psi);
  r.log_float(g, "angF_roll", &attitude_f.phi);
  r.log_float(g, "angF_pitch", &attitude_f.theta);
  r.log_float(g, "angF_yaw", &attitude_f.psi);
  r.log_float(g, "accRef_x", &linear_accel_ref.x);
  r.log_float(g, "accRef_y", &linear_accel_ref.y);
  r.log_float(g, "accRef_z", &linear_accel_ref.z);
  r.log_float(g, "accS_x", &linear_accel_s.x);
  r.log_float(g, "accS_y", &linear_accel_s.y);
  r.log_float(g, "accS_z", &linear_accel_s.z);
  r.log_float(g, "accF_x", &linear_accel_f.x);
  r.log_float(g, "accF_y", &linear_accel_f.y);
  r.log_float(g, "accF_z", &linear_accel_f.z);
  r.log_float(g, "accFT_x", &linear_accel_ft.x);
  r.log_float(g, "accFT_y", &linear_accel_ft.y);
  r.log_float(g, "accFT_z", &linear_accel_ft.z);
  r.log_float(g, "accErr_x", &linear_accel_err.x);
  r.log_float(g, "accErr_y", &linear_accel_err.y);
  r.log_float(g, "accErr_z", &linear_accel_err.z);
  r.log_float(g, "phi_tilde", &phi_tilde);
  r.log_float(g, "theta_tilde", &theta_tilde);
  r.log_float(g, "T_tilde", &T_tilde);
  r.log_float(g, "T_inner", &T_inner);
  r.log_float(g, "T_inner_f", &T_inner_f);
  r.log_float(g, "T_incremented", &T_incremented);
  r.log_float(g, "cmd_phi", &attitude_c.phi);
  r.log_float(g, "cmd_theta", &attitude_c.theta);
}

}  // namespace crazysim::fw
