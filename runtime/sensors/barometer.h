// The barometer (BMP388-like) at 50 Hz: altitude above sea level of a lab at sea level,
// so that it reads the true height plus noise and a per-drone offset when noise is on.
#pragma once

#include <cstdint>

#include "firmware/crazyflie.h"
#include "runtime/random/random_stream.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

struct BarometerConfig {
  int period_ticks = 20;        // 50 Hz at 1 kHz
  double noise_m = 0.04;        // white noise per sample (std dev)
  double offset_max_m = 0.10;   // per-drone constant offset, uniform in +-
  double lab_altitude_m = 0.0;  // height of the floor above sea level
};

class Barometer {
 public:
  Barometer(bool noise, std::uint64_t seed, int drone, const BarometerConfig& config = {});

  // On the ticks of its rate, sets baro_fresh and baro_asl_m; otherwise clears baro_fresh.
  void sample(std::uint64_t tick, const DroneTruth& truth, fw::SensorInput& out);

 private:
  bool noise_;
  BarometerConfig config_;
  RandomStream rng_;
  double offset_m_ = 0;
};

}  // namespace crazysim::rt
