#include "runtime/ground/mpc/pose_filter.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt::mpc {

Eigen::Vector3d euler_zyx(const Eigen::Quaterniond& qn) {
  const Eigen::Quaterniond q = qn.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double s = std::clamp(2 * (w * y - z * x), -1.0, 1.0);
  const double pitch = std::asin(s);
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {roll, pitch, yaw};
}

void PoseFilter::add_pose(double t_s, const Eigen::Vector3d& position_m,
                          const Eigen::Quaterniond& attitude) {
  const double r = config_.position_noise_m * config_.position_noise_m;
  if (!have_) {
    have_ = true;
    t_s_ = t_s;
    p_ = position_m;
    v_.setZero();
    P_ << r, 0, 0, 1.0;  // velocity unknown to about 1 m/s
    rpy_ = euler_zyx(attitude);
    return;
  }
  const double dt = t_s - t_s_;
  if (dt < 0) return;
  // Predict (constant velocity, white acceleration of density q).
  const double q = config_.accel_density_mps2 * config_.accel_density_mps2;
  Eigen::Matrix2d F;
  F << 1, dt, 0, 1;
  Eigen::Matrix2d Q;
  Q << q * dt * dt * dt / 3, q * dt * dt / 2, q * dt * dt / 2, q * dt;
  P_ = F * P_ * F.transpose() + Q;
  p_ += v_ * dt;
  // Update with the measured position.
  const double s = P_(0, 0) + r;
  const Eigen::Vector2d k(P_(0, 0) / s, P_(1, 0) / s);
  const Eigen::Vector3d innovation = position_m - p_;
  p_ += k[0] * innovation;
  v_ += k[1] * innovation;
  const Eigen::Matrix2d I_KH = (Eigen::Matrix2d() << 1 - k[0], 0, -k[1], 1).finished();
  P_ = I_KH * P_;
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  t_s_ = t_s;
  rpy_ = euler_zyx(attitude);
}

State PoseFilter::state_at(double t_s) const {
  State x;
  const double dt = std::max(0.0, t_s - t_s_);
  x.segment<3>(0) = p_ + v_ * dt;
  x.segment<3>(3) = v_;
  x.segment<3>(6) = rpy_;
  return x;
}

}  // namespace crazysim::rt::mpc
