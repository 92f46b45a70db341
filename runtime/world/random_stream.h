// Seeded random streams derived from (seed, drone, stream): the only randomness of the
// world and its sensors. Same inputs, same numbers, on every machine (no std
// distributions, whose algorithms the standard leaves open).
#pragma once

#include <cmath>
#include <cstdint>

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
};

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, int drone, Stream stream) {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(drone) + 1)) ^
                      (static_cast<std::uint64_t>(stream) << 48);
    for (auto& s : s_) s = splitmix(x);
  }

  // Uniform 64-bit integer (xoshiro256**).
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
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
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace crazysim::rt
