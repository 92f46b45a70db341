// The sensor task's calibration at rest (sensors_bmi088_bmp3xx.c): the gyro bias is the
// mean of 1024 samples whose variance is below the driver's threshold on every axis; the
// accelerometer scale is the mean magnitude of 200 samples (1 g at rest).
// From then on every gyro sample has the bias subtracted and every accelerometer sample is
// divided by the scale, so that a still drone reads 0 deg/s and 1 g.
//
// Deviations, on purpose: the variance is judged over consecutive blocks of 1024 samples
// rather than a sliding window (same result for a drone at rest; a drone moved during the
// first block calibrates one block later); the accelerometer scale comes from the first 200
// samples, at the same time as the first gyro block rather than after the bias is found
// (a scenario may take off 1 s after boot, a real drone is powered on, connected and still
// for seconds before that); and the stabilizer is not held back until the bias is found
// (the real loop waits for it): until then the samples pass through uncorrected.
#pragma once

#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class SensorCalibration {
 public:
  static constexpr int kBiasSamples = 1024;
  static constexpr int kAccScaleSamples = 200;
  // GYRO_VARIANCE_BASE, 5000 LSB^2 at 16.384 LSB per deg/s (the +-2000 deg/s range).
  static constexpr float kGyroVarianceDps2 = 5000.0f / (16.384f * 16.384f);

  // Takes one raw 1 kHz sample (acc in g, gyro in deg/s) and corrects it in place.
  void apply(Axis3f* acc_g, Axis3f* gyro_dps);

  bool gyro_bias_found() const { return gyro_bias_found_; }
  bool acc_scale_found() const { return acc_scale_found_; }
  const Axis3f& gyro_bias_dps() const { return bias_; }
  float acc_scale() const { return acc_scale_; }

 private:
  void add_gyro_sample(const Axis3f& g);

  bool gyro_bias_found_ = false;
  bool acc_scale_found_ = false;
  int n_ = 0;
  double sum_[3] = {0, 0, 0}, sum_sq_[3] = {0, 0, 0};
  Axis3f bias_;
  int acc_n_ = 0;
  double acc_sum_ = 0;
  float acc_scale_ = 1.0f;
};

}  // namespace crazysim::fw
