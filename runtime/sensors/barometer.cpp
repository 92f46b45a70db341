#include "runtime/sensors/barometer.h"

namespace crazysim::rt {

Barometer::Barometer(bool noise, std::uint64_t seed, int drone, const BarometerConfig& config)
    : noise_(noise), config_(config), rng_(seed, drone, Stream::Baro) {
  if (noise_) {
    RandomStream bias(seed, drone, Stream::BaroBias);
    offset_m_ = bias.uniform(-config.offset_max_m, config.offset_max_m);
  }
}

void Barometer::sample(std::uint64_t tick, const DroneTruth& truth, fw::SensorInput& out) {
  out.baro_fresh = tick % static_cast<std::uint64_t>(config_.period_ticks) == 0;
  if (!out.baro_fresh) return;
  double asl = config_.lab_altitude_m + truth.position_m.z();
  if (noise_) asl += offset_m_ + config_.noise_m * rng_.normal();
  out.baro_asl_m = static_cast<float>(asl);
}

}  // namespace crazysim::rt
