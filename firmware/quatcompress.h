// The "smallest three" quaternion compression of the firmware (quatcompress.h):
// 2-bit index of the largest component, the other three as sign + 9-bit magnitude.
#pragma once

#include <cmath>
#include <cstdint>

namespace crazysim::fw {

// q = {x, y, z, w}, unit norm.
inline std::uint32_t quat_compress(const float q[4]) {
  int i_largest = 0;
  for (int i = 1; i < 4; ++i) {
    if (std::fabs(q[i]) > std::fabs(q[i_largest])) i_largest = i;
  }
  // The largest is forced positive (q and -q are the same rotation).
  const bool negate = q[i_largest] < 0;
  const float kScale = 511.0f / 0.70710678f;  // 511 / sqrt(1/2)
  std::uint32_t comp = static_cast<std::uint32_t>(i_largest);
  for (int i = 0; i < 4; ++i) {
    if (i == i_largest) continue;
    const bool negbit = (q[i] < 0) ^ negate;
    const std::uint32_t mag = static_cast<std::uint32_t>(kScale * std::fabs(q[i]) + 0.5f);
    comp = (comp << 10) | (static_cast<std::uint32_t>(negbit) << 9) | (mag & 0x1FF);
  }
  return comp;
}

inline void quat_decompress(std::uint32_t comp, float q[4]) {
  const int i_largest = static_cast<int>(comp >> 30);
  const float kInvScale = 0.70710678f / 511.0f;
  float sum_squares = 0;
  for (int i = 3; i >= 0; --i) {
    if (i == i_largest) continue;
    const std::uint32_t mag = comp & 0x1FF;
    const std::uint32_t negbit = (comp >> 9) & 0x1;
    comp >>= 10;
    q[i] = kInvScale * static_cast<float>(mag);
    if (negbit) q[i] = -q[i];
    sum_squares += q[i] * q[i];
  }
  const float rest = 1.0f - sum_squares;
  q[i_largest] = rest > 0 ? std::sqrt(rest) : 0.0f;
}

}  // namespace crazysim::fw
