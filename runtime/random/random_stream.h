// Seeded random streams derived from (seed, drone, stream): the only randomness of the
// world and its sensors. Same inputs, same numbers, on every machine (no std
// distributions, whose algorithms the standard leaves open).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "runtime/random/xoshiro256.h"

namespace crazysim::rt {

// Which consumer a stream feeds; each gets its own sequence.
enum class Stream : std::uint32_t {
  Imu = 1,
  Baro = 2,
  Flow = 3,
  Mocap = 4,
  Wind = 5,
  Bias = 6,
  BaroBias = 7,
  Ranger = 8,
};

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, int drone, Stream stream)
      : engine_(seed_state(seed, drone, stream)) {}

  // Uniform 64-bit integer.
  std::uint64_t next() { return engine_.next(); }
  // Uniform in [0, 1).
  double uniform() { return engine_.uniform(); }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal (Box-Muller: two values per draw, the second kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  static std::array<std::uint64_t, 4> seed_state(std::uint64_t seed, int drone, Stream stream) {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(drone) + 1)) ^
                      (static_cast<std::uint64_t>(stream) << 48);
    std::array<std::uint64_t, 4> s{};
    for (auto& v : s) v = splitmix64_next(x);
    return s;
  }
  Xoshiro256ss engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace crazysim::rt
