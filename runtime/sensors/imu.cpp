#include "runtime/sensors/imu.h"

#include <cmath>

namespace crazysim::rt {

namespace {
constexpr double kRadToDeg = 57.29577951308232;
// The firmware's unit of acceleration.
constexpr double kG = 9.81;
}  // namespace

Imu::Imu(bool noise, std::uint64_t seed, int drone, const ImuNoiseConfig& config)
    : noise_(noise), config_(config), rng_(seed, drone, Stream::Imu) {
  if (!noise_) return;
  // Per-drone constants come from their own stream so that they do not shift when the
  // sample count changes.
  RandomStream bias(seed, drone, Stream::Bias);
  const double sqrt_rate = std::sqrt(config.rate_hz);
  for (int i = 0; i < 3; ++i) {
    accel_bias_g_[i] = bias.uniform(-config.accel_bias_max_g, config.accel_bias_max_g);
    gyro_bias_dps_[i] = bias.uniform(-config.gyro_bias_max_dps, config.gyro_bias_max_dps);
    gyro_scale_[i] = 1 + bias.uniform(-config.gyro_scale_error_max, config.gyro_scale_error_max);
    accel_sigma_g_[i] = config.accel_density_ug_rthz[i] * 1e-6 * sqrt_rate;
  }
  gyro_sigma_dps_ = config.gyro_density_dps_rthz * sqrt_rate;
}

void Imu::sample(const DroneTruth& truth, fw::SensorInput& out) {
  for (int i = 0; i < 3; ++i) {
    double acc = truth.specific_force_body_mps2[i] / kG;
    double gyro = truth.omega_body_rps[i] * kRadToDeg;
    if (noise_) {
      acc += accel_bias_g_[i] + accel_sigma_g_[i] * rng_.normal();
      gyro = gyro * gyro_scale_[i] + gyro_bias_dps_[i] + gyro_sigma_dps_ * rng_.normal();
    }
    out.acc_g[i] = static_cast<float>(acc);
    out.gyro_dps[i] = static_cast<float>(gyro);
  }
}

}  // namespace crazysim::rt
