#include "firmware/estimator/kalman_core.h"

#include <cmath>
#include <cstring>

#include "firmware/math_util.h"

namespace crazysim::fw {

namespace {
constexpr float kMaxCovariance = 100.0f;
constexpr float kMinCovariance = 1e-6f;
constexpr float kRollPitchZeroReversion = 0.001f;
constexpr float kEps = 1e-6f;

// P = A P A^T for 9x9, the sums in the order of the dense loops (over k of A_ik P_kj, then
// over l of (AP)_il A_jl, increasing k and l), written row by row so that the innermost
// loops run over contiguous memory. Terms with a zero A_ik are skipped (adding a signed
// zero changes no non-zero sum); the prediction's A has 48 non-zeros of 81. The real
// firmware multiplies the dense matrices.
void conjugate(const float A[kcDim][kcDim], float P[kcDim][kcDim]) {
  float AP[kcDim][kcDim] = {};
  for (int i = 0; i < kcDim; ++i) {
    for (int k = 0; k < kcDim; ++k) {
      const float a = A[i][k];
      if (a == 0.0f) continue;
      for (int j = 0; j < kcDim; ++j) AP[i][j] += a * P[k][j];
    }
  }
  float At[kcDim][kcDim];
  for (int i = 0; i < kcDim; ++i) {
    for (int j = 0; j < kcDim; ++j) At[j][i] = A[i][j];
  }
  for (int i = 0; i < kcDim; ++i) {
    float row[kcDim] = {};
    for (int l = 0; l < kcDim; ++l) {
      const float c = AP[i][l];
      for (int j = 0; j < kcDim; ++j) row[j] += c * At[l][j];
    }
    for (int j = 0; j < kcDim; ++j) P[i][j] = row[j];
  }
}

void identity(float A[kcDim][kcDim]) {
  std::memset(A, 0, sizeof(float) * kcDim * kcDim);
  for (int i = 0; i < kcDim; ++i) A[i][i] = 1.0f;
}

void attitude_block(float A[kcDim][kcDim], float d0, float d1, float d2) {
  A[kcD0][kcD0] = 1 - d1 * d1 / 2 - d2 * d2 / 2;
  A[kcD0][kcD1] = d2 + d0 * d1 / 2;
  A[kcD0][kcD2] = -d1 + d0 * d2 / 2;
  A[kcD1][kcD0] = -d2 + d0 * d1 / 2;
  A[kcD1][kcD1] = 1 - d0 * d0 / 2 - d2 * d2 / 2;
  A[kcD1][kcD2] = d0 + d1 * d2 / 2;
  A[kcD2][kcD0] = d1 + d0 * d2 / 2;
  A[kcD2][kcD1] = -d0 + d1 * d2 / 2;
  A[kcD2][kcD2] = 1 - d0 * d0 / 2 - d1 * d1 / 2;
}
}  // namespace

void KalmanCore::init(const KalmanCoreParams& params, std::uint32_t now_ms) {
  std::memset(S, 0, sizeof(S));
  std::memset(P, 0, sizeof(P));
  bounds_clean_ = false;
  S[kcX] = params.initialX;
  S[kcY] = params.initialY;
  S[kcZ] = params.initialZ;
  initialQuaternion[0] = std::cos(params.initialYaw / 2);
  initialQuaternion[1] = 0;
  initialQuaternion[2] = 0;
  initialQuaternion[3] = std::sin(params.initialYaw / 2);
  for (int i = 0; i < 4; ++i) q[i] = initialQuaternion[i];
  update_rotation();
  const float pxy = params.stdDevInitialPosition_xy, pz = params.stdDevInitialPosition_z;
  const float v = params.stdDevInitialVelocity;
  const float rp = params.stdDevInitialAttitude_rollpitch, y = params.stdDevInitialAttitude_yaw;
  P[kcX][kcX] = pxy * pxy;
  P[kcY][kcY] = pxy * pxy;
  P[kcZ][kcZ] = pz * pz;
  P[kcPX][kcPX] = P[kcPY][kcPY] = P[kcPZ][kcPZ] = v * v;
  P[kcD0][kcD0] = P[kcD1][kcD1] = rp * rp;
  P[kcD2][kcD2] = y * y;
  lastPredictionMs = now_ms;
  lastProcessNoiseUpdateMs = now_ms;
  isUpdated = false;
}

void KalmanCore::update_rotation() {
  const float q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  R[0][0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3;
  R[0][1] = 2 * q1 * q2 - 2 * q0 * q3;
  R[0][2] = 2 * q1 * q3 + 2 * q0 * q2;
  R[1][0] = 2 * q1 * q2 + 2 * q0 * q3;
  R[1][1] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3;
  R[1][2] = 2 * q2 * q3 - 2 * q0 * q1;
  R[2][0] = 2 * q1 * q3 - 2 * q0 * q2;
  R[2][1] = 2 * q2 * q3 + 2 * q0 * q1;
  R[2][2] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3;
}

void KalmanCore::enforce_bounds() {
  // Symmetrise, cap at the maximum (NaN too: `!(p <= max)`), floor the diagonal: the
  // firmware's loop, whose (i, j) and (j, i) get the same value 0.5 P_ij + 0.5 P_ji, here
  // over the whole matrix against its transpose, so that the loops run over contiguous
  // memory without branches.
  float T[kcDim][kcDim];
  for (int i = 0; i < kcDim; ++i) {
    for (int j = 0; j < kcDim; ++j) T[j][i] = P[i][j];
  }
  for (int i = 0; i < kcDim; ++i) {
    for (int j = 0; j < kcDim; ++j) {
      const float p = 0.5f * P[i][j] + 0.5f * T[i][j];
      P[i][j] = p <= kMaxCovariance ? p : kMaxCovariance;
    }
  }
  for (int i = 0; i < kcDim; ++i) {
    if (P[i][i] < kMinCovariance) P[i][i] = kMinCovariance;
  }
  // Symmetric and capped now: the next pass changes nothing off the diagonal, unless an
  // entry's half is inexact (0.5 x + 0.5 x != x): a subnormal or smallest-exponent value
  // with an odd last bit.
  std::uint32_t w[kcDim * kcDim];
  std::memcpy(w, P, sizeof w);
  std::uint32_t subnormal = 0;
  for (int k = 0; k < kcDim * kcDim; ++k) {
    subnormal |= static_cast<std::uint32_t>((w[k] & 0x7F800000u) <= 0x00800000u) & w[k];
  }
  subnormal &= 1u;
  bounds_clean_ = subnormal == 0;
}

void KalmanCore::enforce_bounds_after_diagonal_change() {
  if (!bounds_clean_) {
    enforce_bounds();
    return;
  }
  // Exactly what the full pass would do to a clean matrix whose diagonal alone changed.
  for (int i = 0; i < kcDim; ++i) {
    const float p = P[i][i];
    P[i][i] = p <= kMaxCovariance ? p : kMaxCovariance;
    if (P[i][i] < kMinCovariance) P[i][i] = kMinCovariance;
  }
}

void KalmanCore::predict(const Axis3f& acc, const Axis3f& gyro, std::uint32_t now_ms,
                         bool quad_is_flying) {
  const float dt = static_cast<float>(now_ms - lastPredictionMs) / 1000.0f;
  if (dt <= 0) return;
  const float g = kGravity;
  float A[kcDim][kcDim];
  identity(A);
  // Position from body-frame velocity.
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) A[kcX + r][kcPX + c] = R[r][c] * dt;
  }
  // Position from attitude error.
  for (int r = 0; r < 3; ++r) {
    A[kcX + r][kcD0] = (S[kcPY] * R[r][2] - S[kcPZ] * R[r][1]) * dt;
    A[kcX + r][kcD1] = (-S[kcPX] * R[r][2] + S[kcPZ] * R[r][0]) * dt;
    A[kcX + r][kcD2] = (S[kcPX] * R[r][1] - S[kcPY] * R[r][0]) * dt;
  }
  // Body-frame velocity from body-frame velocity (the gyro's cross product).
  A[kcPX][kcPX] = 1;
  A[kcPY][kcPX] = -gyro.z * dt;
  A[kcPZ][kcPX] = gyro.y * dt;
  A[kcPX][kcPY] = gyro.z * dt;
  A[kcPY][kcPY] = 1;
  A[kcPZ][kcPY] = -gyro.x * dt;
  A[kcPX][kcPZ] = -gyro.y * dt;
  A[kcPY][kcPZ] = gyro.x * dt;
  A[kcPZ][kcPZ] = 1;
  // Body-frame velocity from attitude error (gravity seen in the body).
  A[kcPX][kcD0] = 0;
  A[kcPY][kcD0] = -g * R[2][2] * dt;
  A[kcPZ][kcD0] = g * R[2][1] * dt;
  A[kcPX][kcD1] = g * R[2][2] * dt;
  A[kcPY][kcD1] = 0;
  A[kcPZ][kcD1] = -g * R[2][0] * dt;
  A[kcPX][kcD2] = -g * R[2][1] * dt;
  A[kcPY][kcD2] = g * R[2][0] * dt;
  A[kcPZ][kcD2] = 0;
  // Attitude error from attitude error.
  attitude_block(A, gyro.x * dt / 2, gyro.y * dt / 2, gyro.z * dt / 2);
  conjugate(A, P);

  const float dt2 = dt * dt;
  const float spx = S[kcPX], spy = S[kcPY], spz = S[kcPZ];
  float dx, dy, dz;
  if (quad_is_flying) {
    // Thrust only along body z: use only the z accelerometer.
    dx = spx * dt;
    dy = spy * dt;
    dz = spz * dt + acc.z * dt2 / 2.0f;
    S[kcPX] += dt * (gyro.z * spy - gyro.y * spz - g * R[2][0]);
    S[kcPY] += dt * (-gyro.z * spx + gyro.x * spz - g * R[2][1]);
    S[kcPZ] += dt * (acc.z + gyro.y * spx - gyro.x * spy - g * R[2][2]);
  } else {
    // On the ground or carried: the acceleration may point anywhere.
    dx = spx * dt + acc.x * dt2 / 2.0f;
    dy = spy * dt + acc.y * dt2 / 2.0f;
    dz = spz * dt + acc.z * dt2 / 2.0f;
    S[kcPX] += dt * (acc.x + gyro.z * spy - gyro.y * spz - g * R[2][0]);
    S[kcPY] += dt * (acc.y - gyro.z * spx + gyro.x * spz - g * R[2][1]);
    S[kcPZ] += dt * (acc.z + gyro.y * spx - gyro.x * spy - g * R[2][2]);
  }
  S[kcX] += R[0][0] * dx + R[0][1] * dy + R[0][2] * dz;
  S[kcY] += R[1][0] * dx + R[1][1] * dy + R[1][2] * dz;
  S[kcZ] += R[2][0] * dx + R[2][1] * dy + R[2][2] * dz - g * dt2 / 2.0f;

  // Attitude: rotate by the integrated gyro, as a quaternion.
  const float wx = dt * gyro.x, wy = dt * gyro.y, wz = dt * gyro.z;
  const float angle = std::sqrt(wx * wx + wy * wy + wz * wz) + kEps;
  const float ca = std::cos(angle / 2.0f), sa = std::sin(angle / 2.0f);
  const float dq[4] = {ca, sa * wx / angle, sa * wy / angle, sa * wz / angle};
  float t[4];
  t[0] = dq[0] * q[0] - dq[1] * q[1] - dq[2] * q[2] - dq[3] * q[3];
  t[1] = dq[1] * q[0] + dq[0] * q[1] + dq[3] * q[2] - dq[2] * q[3];
  t[2] = dq[2] * q[0] - dq[3] * q[1] + dq[0] * q[2] + dq[1] * q[3];
  t[3] = dq[3] * q[0] + dq[2] * q[1] - dq[1] * q[2] + dq[0] * q[3];
  if (!quad_is_flying) {
    // On the ground, let roll and pitch drift back to level.
    const float keep = 1.0f - kRollPitchZeroReversion;
    for (int i = 0; i < 4; ++i) t[i] = keep * t[i] + kRollPitchZeroReversion * initialQuaternion[i];
  }
  const float n = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2] + t[3] * t[3]) + kEps;
  for (int i = 0; i < 4; ++i) q[i] = t[i] / n;
  isUpdated = true;
  lastPredictionMs = now_ms;
}

void KalmanCore::add_process_noise(const KalmanCoreParams& p, std::uint32_t now_ms) {
  const float dt = static_cast<float>(now_ms - lastProcessNoiseUpdateMs) / 1000.0f;
  if (dt > 0) {
    const float pos_xy = p.procNoiseAcc_xy * dt * dt + p.procNoiseVel * dt + p.procNoisePos;
    const float pos_z = p.procNoiseAcc_z * dt * dt + p.procNoiseVel * dt + p.procNoisePos;
    P[kcX][kcX] += pos_xy * pos_xy;
    P[kcY][kcY] += pos_xy * pos_xy;
    P[kcZ][kcZ] += pos_z * pos_z;
    const float vel_xy = p.procNoiseAcc_xy * dt + p.procNoiseVel;
    const float vel_z = p.procNoiseAcc_z * dt + p.procNoiseVel;
    P[kcPX][kcPX] += vel_xy * vel_xy;
    P[kcPY][kcPY] += vel_xy * vel_xy;
    P[kcPZ][kcPZ] += vel_z * vel_z;
    const float att_rp = p.measNoiseGyro_rollpitch * dt + p.procNoiseAtt;
    const float att_y = p.measNoiseGyro_yaw * dt + p.procNoiseAtt;
    P[kcD0][kcD0] += att_rp * att_rp;
    P[kcD1][kcD1] += att_rp * att_rp;
    P[kcD2][kcD2] += att_y * att_y;
    lastProcessNoiseUpdateMs = now_ms;
  }
  enforce_bounds_after_diagonal_change();
}

void KalmanCore::scalar_update(const float h[kcDim], float error, float std_meas_noise) {
  if (!std::isfinite(error) || !(std_meas_noise > 0)) return;
  float PHt[kcDim];
  for (int i = 0; i < kcDim; ++i) {
    float s = 0;
    for (int k = 0; k < kcDim; ++k) s += P[i][k] * h[k];
    PHt[i] = s;
  }
  const float r = std_meas_noise * std_meas_noise;
  float HPHR = r;
  for (int i = 0; i < kcDim; ++i) HPHR += h[i] * PHt[i];
  float K[kcDim];
  for (int i = 0; i < kcDim; ++i) {
    K[i] = PHt[i] / HPHR;
    S[i] += K[i] * error;
  }
  // Joseph form, P = (I - K h^T) P (I - K h^T)^T + r K K^T, in O(n^2) instead of the
  // firmware's dense 9x9 products: (I - K h^T) P = P - K (h^T P) = M, then
  // M (I - K h^T)^T = M - (M h) K^T. The same two products, so the same numerics (P stays
  // symmetric and positive), up to the rounding of the sums.
  float hP[kcDim];
  for (int j = 0; j < kcDim; ++j) {
    float s = 0;
    for (int k = 0; k < kcDim; ++k) s += h[k] * P[k][j];
    hP[j] = s;
  }
  float M[kcDim][kcDim];
  for (int i = 0; i < kcDim; ++i) {
    for (int j = 0; j < kcDim; ++j) M[i][j] = P[i][j] - K[i] * hP[j];
  }
  float Mh[kcDim];
  for (int i = 0; i < kcDim; ++i) {
    float s = 0;
    for (int k = 0; k < kcDim; ++k) s += M[i][k] * h[k];
    Mh[i] = s;
  }
  for (int i = 0; i < kcDim; ++i) {
    for (int j = 0; j < kcDim; ++j) P[i][j] = M[i][j] - Mh[i] * K[j] + K[i] * r * K[j];
  }
  enforce_bounds();
  isUpdated = true;
}

void KalmanCore::update_with_position(const float pos[3], float std_dev) {
  for (int i = 0; i < 3; ++i) {
    float h[kcDim] = {0};
    h[kcX + i] = 1;
    scalar_update(h, pos[i] - S[kcX + i], std_dev);
  }
}

void KalmanCore::update_with_pose(const float pos[3], const float qm[4], float std_dev_pos,
                                  float std_dev_quat) {
  update_with_position(pos, std_dev_pos);
  // Residual rotation q_ekf^-1 * q_measured, as a small angle (2 / w times the vector part).
  const float ew = q[0], ex = -q[1], ey = -q[2], ez = -q[3];  // inverse of the unit q
  const float mx = qm[0], my = qm[1], mz = qm[2], mw = qm[3];
  const float rw = ew * mw - ex * mx - ey * my - ez * mz;
  const float rx = ew * mx + ex * mw + ey * mz - ez * my;
  const float ry = ew * my - ex * mz + ey * mw + ez * mx;
  const float rz = ew * mz + ex * my - ey * mx + ez * mw;
  if (std::fabs(rw) < 1e-6f) return;
  const float err[3] = {2.0f / rw * rx, 2.0f / rw * ry, 2.0f / rw * rz};
  for (int i = 0; i < 3; ++i) {
    float h[kcDim] = {0};
    h[kcD0 + i] = 1;
    scalar_update(h, err[i], std_dev_quat);
  }
}

void KalmanCore::update_with_tof(float distance, float std_dev) {
  // Only when the sensor sees the floor well enough (h -> infinity as R22 -> 0).
  if (std::fabs(R[2][2]) > 0.1f && R[2][2] > 0) {
    float angle = std::fabs(std::acos(constrain(R[2][2], -1.0f, 1.0f))) - radians(15.0f / 2.0f);
    if (angle < 0.0f) angle = 0.0f;
    const float predicted = S[kcZ] / std::cos(angle);
    float h[kcDim] = {0};
    h[kcZ] = 1.0f / std::cos(angle);
    scalar_update(h, distance - predicted, std_dev);
  }
}

void KalmanCore::update_with_flow(float dpixel_x, float dpixel_y, float dt, float std_dev,
                                  const Axis3f& gyro_dps) {
  constexpr float kNpix = 35.0f;           // pixels
  constexpr float kThetaPix = 0.71674f;    // rad, aperture
  constexpr float kFlowResolution = 0.1f;  // the deck counts 10x the motion pixels
  const float omegax_b = radians(gyro_dps.x);
  const float omegay_b = radians(gyro_dps.y);
  const float dx_g = S[kcPX];
  const float dy_g = S[kcPY];
  const float z_g = S[kcZ] < 0.1f ? 0.1f : S[kcZ];  // avoid the singularity on the ground
  const float k = kNpix * dt / kThetaPix;
  float hx[kcDim] = {0};
  predictedNX = k * ((dx_g * R[2][2] / z_g) - omegay_b);
  measuredNX = dpixel_x * kFlowResolution;
  hx[kcZ] = k * ((R[2][2] * dx_g) / (-z_g * z_g));
  hx[kcPX] = k * (R[2][2] / z_g);
  scalar_update(hx, measuredNX - predictedNX, std_dev * kFlowResolution);
  float hy[kcDim] = {0};
  predictedNY = k * ((dy_g * R[2][2] / z_g) + omegax_b);
  measuredNY = dpixel_y * kFlowResolution;
  hy[kcZ] = k * ((R[2][2] * dy_g) / (-z_g * z_g));
  hy[kcPY] = k * (R[2][2] / z_g);
  scalar_update(hy, measuredNY - predictedNY, std_dev * kFlowResolution);
}

void KalmanCore::update_with_height(float height, float std_dev) {
  float h[kcDim] = {0};
  h[kcZ] = 1;
  scalar_update(h, height - S[kcZ], std_dev);
}

void KalmanCore::finalize() {
  // As the real firmware: nothing to do when neither a prediction nor a measurement changed
  // the state since the last finalize (the attitude error is zero, the covariance bounded).
  if (!isUpdated) return;
  const float v0 = S[kcD0], v1 = S[kcD1], v2 = S[kcD2];
  if ((std::fabs(v0) > 0.1e-3f || std::fabs(v1) > 0.1e-3f || std::fabs(v2) > 0.1e-3f) &&
      (std::fabs(v0) < 10 && std::fabs(v1) < 10 && std::fabs(v2) < 10)) {
    const float angle = std::sqrt(v0 * v0 + v1 * v1 + v2 * v2) + kEps;
    const float ca = std::cos(angle / 2.0f), sa = std::sin(angle / 2.0f);
    const float dq[4] = {ca, sa * v0 / angle, sa * v1 / angle, sa * v2 / angle};
    float t[4];
    t[0] = dq[0] * q[0] - dq[1] * q[1] - dq[2] * q[2] - dq[3] * q[3];
    t[1] = dq[1] * q[0] + dq[0] * q[1] + dq[3] * q[2] - dq[2] * q[3];
    t[2] = dq[2] * q[0] - dq[3] * q[1] + dq[0] * q[2] + dq[1] * q[3];
    t[3] = dq[3] * q[0] + dq[2] * q[1] - dq[1] * q[2] + dq[0] * q[3];
    const float n = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2] + t[3] * t[3]) + kEps;
    for (int i = 0; i < 4; ++i) q[i] = t[i] / n;
    // Rotate the covariance with the body (second-order approximation).
    float A[kcDim][kcDim];
    identity(A);
    attitude_block(A, v0 / 2, v1 / 2, v2 / 2);
    conjugate(A, P);
  }
  update_rotation();
  S[kcD0] = S[kcD1] = S[kcD2] = 0;
  enforce_bounds();
  isUpdated = false;
}

void KalmanCore::externalize(state_t* state, const Axis3f& acc, std::uint32_t now_ms) const {
  state->position.timestamp = now_ms;
  state->position.x = S[kcX];
  state->position.y = S[kcY];
  state->position.z = S[kcZ];
  state->velocity.timestamp = now_ms;
  state->velocity.x = R[0][0] * S[kcPX] + R[0][1] * S[kcPY] + R[0][2] * S[kcPZ];
  state->velocity.y = R[1][0] * S[kcPX] + R[1][1] * S[kcPY] + R[1][2] * S[kcPZ];
  state->velocity.z = R[2][0] * S[kcPX] + R[2][1] * S[kcPY] + R[2][2] * S[kcPZ];
  // World-frame acceleration in g without gravity.
  state->acc.timestamp = now_ms;
  state->acc.x = R[0][0] * acc.x + R[0][1] * acc.y + R[0][2] * acc.z;
  state->acc.y = R[1][0] * acc.x + R[1][1] * acc.y + R[1][2] * acc.z;
  state->acc.z = R[2][0] * acc.x + R[2][1] * acc.y + R[2][2] * acc.z - 1;
  const float yaw = std::atan2(2 * (q[1] * q[2] + q[0] * q[3]),
                               q[0] * q[0] + q[1] * q[1] - q[2] * q[2] - q[3] * q[3]);
  const float pitch = std::asin(constrain(-2 * (q[1] * q[3] - q[0] * q[2]), -1.0f, 1.0f));
  const float roll = std::atan2(2 * (q[2] * q[3] + q[0] * q[1]),
                                q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3]);
  state->attitude.timestamp = now_ms;
  state->attitude.roll = degrees(roll);
  state->attitude.pitch = -degrees(pitch);  // legacy sign
  state->attitude.yaw = degrees(yaw);
  state->attitudeQuaternion.x = q[1];
  state->attitudeQuaternion.y = q[2];
  state->attitudeQuaternion.z = q[3];
  state->attitudeQuaternion.w = q[0];
}

bool KalmanCore::state_within_bounds(float max_pos, float max_vel) const {
  // As the real one: a NaN state passes (neither comparison holds).
  for (int i = 0; i < 3; ++i) {
    if (max_pos > 0.0f && (S[kcX + i] > max_pos || S[kcX + i] < -max_pos)) return false;
    if (max_vel > 0.0f && (S[kcPX + i] > max_vel || S[kcPX + i] < -max_vel)) return false;
  }
  return true;
}

}  // namespace crazysim::fw
