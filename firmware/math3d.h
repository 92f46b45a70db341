// Quaternions and 3x3 matrices for the geometric controllers, with the conventions of the
// real firmware's math3d.h: quaternions (x, y, z, w) rotate body to world, matrices are
// row-major m[row][col], Euler angles are ZYX roll/pitch/yaw in radians (standard sign).
#pragma once

#include <cmath>

#include "firmware/math_util.h"

namespace crazysim::fw {

struct Quat {
  float x = 0, y = 0, z = 0, w = 1;
};

struct Mat33 {
  float m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

inline Quat qinv(Quat q) { return {-q.x, -q.y, -q.z, q.w}; }
inline Quat qneg(Quat q) { return {-q.x, -q.y, -q.z, -q.w}; }
// The real qqmul(q, p): in Hamilton's notation the product p * q (q applied first).
inline Quat qqmul(Quat q, Quat p) {
  return {q.w * p.x + q.z * p.y - q.y * p.z + q.x * p.w,
          -q.z * p.x + q.w * p.y + q.x * p.z + q.y * p.w,
          q.y * p.x - q.x * p.y + q.w * p.z + q.z * p.w,
          -q.x * p.x - q.y * p.y - q.z * p.z + q.w * p.w};
}
inline Quat qnormalize(Quat q) {
  const float s = 1.0f / std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return {s * q.x, s * q.y, s * q.z, s * q.w};
}

inline Mat33 quat2rotmat(Quat q) {
  const float x = q.x, y = q.y, z = q.z, w = q.w;
  Mat33 r;
  r.m[0][0] = 1 - 2 * y * y - 2 * z * z;
  r.m[0][1] = 2 * x * y - 2 * z * w;
  r.m[0][2] = 2 * x * z + 2 * y * w;
  r.m[1][0] = 2 * x * y + 2 * z * w;
  r.m[1][1] = 1 - 2 * x * x - 2 * z * z;
  r.m[1][2] = 2 * y * z - 2 * x * w;
  r.m[2][0] = 2 * x * z - 2 * y * w;
  r.m[2][1] = 2 * y * z + 2 * x * w;
  r.m[2][2] = 1 - 2 * x * x - 2 * y * y;
  return r;
}

// A rotation matrix's quaternion: magnitudes from the diagonal, signs from the
// off-diagonal differences (w >= 0).
inline Quat mat2quat(const Mat33& a) {
  const auto& m = a.m;
  float w = std::sqrt(std::fmax(0.0f, 1.0f + m[0][0] + m[1][1] + m[2][2])) / 2.0f;
  float x = std::sqrt(std::fmax(0.0f, 1.0f + m[0][0] - m[1][1] - m[2][2])) / 2.0f;
  float y = std::sqrt(std::fmax(0.0f, 1.0f - m[0][0] + m[1][1] - m[2][2])) / 2.0f;
  float z = std::sqrt(std::fmax(0.0f, 1.0f - m[0][0] - m[1][1] + m[2][2])) / 2.0f;
  x = std::copysign(x, m[2][1] - m[1][2]);
  y = std::copysign(y, m[0][2] - m[2][0]);
  z = std::copysign(z, m[1][0] - m[0][1]);
  return {x, y, z, w};
}

inline Vec3 quat2rpy(Quat q) {
  return {std::atan2(2.0f * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y)),
          std::asin(2.0f * (q.w * q.y - q.x * q.z)),
          std::atan2(2.0f * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))};
}

inline Quat rpy2quat(Vec3 rpy) {
  const float cr = std::cos(rpy.x / 2.0f), sr = std::sin(rpy.x / 2.0f);
  const float cp = std::cos(rpy.y / 2.0f), sp = std::sin(rpy.y / 2.0f);
  const float cy = std::cos(rpy.z / 2.0f), sy = std::sin(rpy.z / 2.0f);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

inline Vec3 mvmul(const Mat33& a, Vec3 v) {
  const auto& m = a.m;
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}
inline Mat33 mtranspose(const Mat33& a) {
  Mat33 t;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.m[r][c] = a.m[c][r];
  return t;
}
inline Mat33 mmul(const Mat33& a, const Mat33& b) {
  Mat33 p;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      p.m[r][c] = a.m[r][0] * b.m[0][c] + a.m[r][1] * b.m[1][c] + a.m[r][2] * b.m[2][c];
  return p;
}
inline Mat33 mcolumns(Vec3 a, Vec3 b, Vec3 c) {
  Mat33 r;
  r.m[0][0] = a.x, r.m[0][1] = b.x, r.m[0][2] = c.x;
  r.m[1][0] = a.y, r.m[1][1] = b.y, r.m[1][2] = c.y;
  r.m[2][0] = a.z, r.m[2][1] = b.z, r.m[2][2] = c.z;
  return r;
}
inline Vec3 mcolumn(const Mat33& a, int c) { return {a.m[0][c], a.m[1][c], a.m[2][c]}; }

inline Vec3 veltmul(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline Vec3 vneg(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 vclampscl(Vec3 v, float lo, float hi) {
  return {constrain(v.x, lo, hi), constrain(v.y, lo, hi), constrain(v.z, lo, hi)};
}

}  // namespace crazysim::fw
