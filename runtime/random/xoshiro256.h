// The runtime's one pseudo-random engine, xoshiro256** (Blackman and Vigna), and the
// splitmix64 steps that seed it. Hand-written rather than <random> so that a seed gives
// the same numbers with any standard library. Consumers (the world's RandomStream, the
// radio's LinkRandom) derive their own seeds from (seed, drone, purpose) and shape the
// draws they need.
#pragma once

#include <array>
#include <cstdint>

namespace crazysim::rt {

// splitmix64's output function: a bijective 64-bit mix (also a good hash).
inline std::uint64_t splitmix64_finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// One splitmix64 step: advances x by the golden gamma and returns the mixed value.
inline std::uint64_t splitmix64_next(std::uint64_t& x) {
  x += 0x9E3779B97F4A7C15ull;
  return splitmix64_finalise(x);
}

class Xoshiro256ss {
 public:
  explicit Xoshiro256ss(const std::array<std::uint64_t, 4>& state) : s_(state) {}

  // Uniform 64-bit integer.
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

  // Uniform in [0, 1), from the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> s_;
};

}  // namespace crazysim::rt
