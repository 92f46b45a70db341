// Steady wind plus gusts: a first-order Gauss-Markov process per axis with the scenario's
// gust intensity, the same over the whole arena, deterministic from the seed.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>

#include "runtime/random/random_stream.h"

namespace crazysim::rt {

class Wind {
 public:
  Wind(const Eigen::Vector3d& steady_mps, double gust_mps, std::uint64_t seed,
       double correlation_s = 2.0, double vertical_share = 0.3)
      : steady_(steady_mps), rng_(seed, -1, Stream::Wind), correlation_s_(correlation_s) {
    sigma_ = Eigen::Vector3d(gust_mps, gust_mps, gust_mps * vertical_share);
    if (gust_mps > 0)
      for (int a = 0; a < 3; ++a) gust_[a] = sigma_[a] * rng_.normal();
  }

  // Advances the gusts by dt and returns the air velocity (world frame).
  const Eigen::Vector3d& step(double dt_s) {
    if (sigma_.x() > 0) {
      const double a = std::exp(-dt_s / correlation_s_), b = std::sqrt(1 - a * a);
      for (int i = 0; i < 3; ++i) gust_[i] = a * gust_[i] + b * sigma_[i] * rng_.normal();
    }
    now_ = steady_ + gust_;
    return now_;
  }
  const Eigen::Vector3d& velocity_mps() const { return now_; }

 private:
  Eigen::Vector3d steady_;
  RandomStream rng_;
  double correlation_s_;
  Eigen::Vector3d sigma_;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d now_ = steady_;
};

}  // namespace crazysim::rt
