// The inertial sensors at 1 kHz: accelerometer (g) and gyroscope (deg/s) in the body
// frame, as the firmware's sensor task delivers them, from the world's truth.
// BMI088-like white noise, a constant bias and a gyro scale error per drone when noise is
// on (WorldSpec.sensor_noise); exact values when it is off.
#pragma once

#include <cstdint>

#include "firmware/crazyflie.h"
#include "runtime/random/random_stream.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

// Error model of the IMU (datasheet-like figures, see the firmware spec section 8).
struct ImuNoiseConfig {
  double accel_density_ug_rthz[3] = {160, 160, 190};  // ug/sqrt(Hz)
  double gyro_density_dps_rthz = 0.014;               // deg/s/sqrt(Hz)
  double accel_bias_max_g = 0.020;                    // per-axis constant bias, uniform in +-
  double gyro_bias_max_dps = 1.0;                     // per-axis constant bias, uniform in +-
  double gyro_scale_error_max = 0.01;                 // per-axis scale error, uniform in +-
  double rate_hz = 1000;                              // sample rate (sets the per-sample noise)
};

class Imu {
 public:
  Imu(bool noise, std::uint64_t seed, int drone, const ImuNoiseConfig& config = {});

  // Writes acc_g and gyro_dps of `out` from the truth after the last step (nothing else).
  void sample(const DroneTruth& truth, fw::SensorInput& out);

 private:
  bool noise_;
  ImuNoiseConfig config_;
  RandomStream rng_;
  double accel_bias_g_[3] = {0, 0, 0};
  double gyro_bias_dps_[3] = {0, 0, 0};
  double gyro_scale_[3] = {1, 1, 1};
  double accel_sigma_g_[3] = {0, 0, 0};
  double gyro_sigma_dps_ = 0;
};

}  // namespace crazysim::rt
