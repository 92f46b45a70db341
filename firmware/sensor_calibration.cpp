#include "firmware/sensor_calibration.h"

#include <cmath>

namespace crazysim::fw {

void SensorCalibration::add_gyro_sample(const Axis3f& g) {
  const double v[3] = {g.x, g.y, g.z};
  for (int i = 0; i < 3; ++i) {
    sum_[i] += v[i];
    sum_sq_[i] += v[i] * v[i];
  }
  if (++n_ < kBiasSamples) return;
  bool still = true;
  double mean[3];
  for (int i = 0; i < 3; ++i) {
    mean[i] = sum_[i] / n_;
    const double variance = sum_sq_[i] / n_ - mean[i] * mean[i];
    still = still && std::isfinite(variance) && variance < kGyroVarianceDps2;
  }
  if (still) {
    bias_ = {static_cast<float>(mean[0]), static_cast<float>(mean[1]), static_cast<float>(mean[2])};
    gyro_bias_found_ = true;
  }
  n_ = 0;
  for (int i = 0; i < 3; ++i) sum_[i] = sum_sq_[i] = 0;
}

void SensorCalibration::apply(Axis3f* acc, Axis3f* gyro) {
  if (!gyro_bias_found_) add_gyro_sample(*gyro);
  if (!acc_scale_found_) {
    const double m =
        std::sqrt(double(acc->x) * acc->x + double(acc->y) * acc->y + double(acc->z) * acc->z);
    if (std::isfinite(m)) acc_sum_ += m;
    if (++acc_n_ == kAccScaleSamples) {
      const double scale = acc_sum_ / kAccScaleSamples;
      acc_scale_ = scale > 0.5 && scale < 1.5 ? static_cast<float>(scale) : 1.0f;
      acc_scale_found_ = true;
    }
  }
  if (gyro_bias_found_) {
    gyro->x -= bias_.x;
    gyro->y -= bias_.y;
    gyro->z -= bias_.z;
  }
  if (acc_scale_found_) {
    acc->x /= acc_scale_;
    acc->y /= acc_scale_;
    acc->z /= acc_scale_;
  }
}

}  // namespace crazysim::fw
