// The radio's random streams: one generator per (seed, drone, direction), so that one
// drone's traffic never shifts another drone's draws.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "runtime/random/xoshiro256.h"

namespace crazysim::rt {

// splitmix64 applied to one value: a bijective 64-bit mix.
inline std::uint64_t mix64(std::uint64_t x) {
  return splitmix64_finalise(x + 0x9E3779B97F4A7C15ull);
}

class LinkRandom {
 public:
  // `stream` names the purpose (uplink, downlink, ...), so streams never coincide.
  LinkRandom(std::uint64_t seed, int drone, std::uint64_t stream)
      : engine_(seed_state(seed, drone, stream)) {}

  std::uint64_t next() { return engine_.next(); }

  // Uniform in [0, 1).
  double uniform() { return engine_.uniform(); }

  // Standard normal by Box-Muller; always consumes exactly two draws.
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::array<std::uint64_t, 4> seed_state(std::uint64_t seed, int drone,
                                                 std::uint64_t stream) {
    std::uint64_t k = mix64(mix64(mix64(seed) ^ static_cast<std::uint64_t>(drone + 1)) ^ stream);
    std::array<std::uint64_t, 4> s{};
    for (auto& v : s) {
      k = mix64(k);
      v = k;
    }
    return s;
  }
  Xoshiro256ss engine_;
};

}  // namespace crazysim::rt
