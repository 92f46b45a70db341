// The radio's random streams: one xoshiro256** generator per (seed, drone, direction),
// so that one drone's traffic never shifts another drone's draws. Hand-written rather
// than <random> so that the same seed gives the same bytes with any standard library.
#pragma once

#include <cmath>
#include <cstdint>

namespace crazysim::rt {

// splitmix64's finaliser: a bijective 64-bit mix.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class LinkRandom {
 public:
  // `stream` names the purpose (uplink, downlink, ...), so streams never coincide.
  LinkRandom(std::uint64_t seed, int drone, std::uint64_t stream) {
    std::uint64_t k = mix64(mix64(mix64(seed) ^ static_cast<std::uint64_t>(drone + 1)) ^ stream);
    for (auto& s : s_) {
      k = mix64(k);
      s = k;
    }
  }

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

  // Standard normal by Box-Muller; always consumes exactly two draws.
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace crazysim::rt
