// Small float helpers of the flight stack (constrain, angle wrap, quaternion to Euler).
#pragma once

#include <cmath>

namespace crazysim::fw {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kGravity = 9.81f;  // m/s^2, as the firmware's GRAVITY_MAGNITUDE

inline float constrain(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }
inline float radians(float deg) { return deg * (kPi / 180.0f); }
inline float degrees(float rad) { return rad * (180.0f / kPi); }

// Wraps an angle in degrees to [-180, 180].
inline float cap_angle_deg(float a) {
  if (a >= -180.0f && a <= 180.0f) return a;
  if (!std::isfinite(a)) return 0.0f;  // a NaN or infinite yaw must not hang the loop
  float r = std::fmod(a, 360.0f);
  if (r > 180.0f) r -= 360.0f;
  if (r < -180.0f) r += 360.0f;
  return r;
}

// Wraps an angle in radians to [-pi, pi].
inline float wrap_pi(float a) {
  float r = std::fmod(a + kPi, 2.0f * kPi);
  if (r < 0) r += 2.0f * kPi;
  return r - kPi;
}

// math3d.h's normalize_radians: the angle moved into [-pi, pi] by a truncated fmod around
// the pi of its own sign (the planner's yaws; not wrap_pi's arithmetic).
inline float normalize_radians(float a) {
  const float signed_pi = std::copysign(kPi, a);
  return std::fmod(a + signed_pi, 2 * kPi) - signed_pi;
}

// math3d.h's shortest_signed_angle_radians: goal - start moved into [-pi, pi) by a floored
// modulo.
inline float shortest_signed_angle_radians(float start, float goal) {
  const float x = goal - start + kPi;
  const float n = 2 * kPi;
  return x - std::floor(x / n) * n - kPi;
}

struct Vec3 {
  float x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(float s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float norm(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(Vec3 a) {
  float n = norm(a);
  return n > 0 ? (1.0f / n) * a : Vec3{};
}

// Roll, pitch, yaw (rad, ZYX, standard sign: positive pitch = nose down) of a unit
// quaternion.
inline Vec3 quat_to_rpy(float qx, float qy, float qz, float qw) {
  Vec3 r;
  r.x = std::atan2(2.0f * (qw * qx + qy * qz), 1.0f - 2.0f * (qx * qx + qy * qy));
  r.y = std::asin(constrain(2.0f * (qw * qy - qx * qz), -1.0f, 1.0f));
  r.z = std::atan2(2.0f * (qw * qz + qx * qy), 1.0f - 2.0f * (qy * qy + qz * qz));
  return r;
}

}  // namespace crazysim::fw
