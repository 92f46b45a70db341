// The state the ground-station MPC starts each solve from, estimated from the motion-capture
// pose stream (position and attitude, no velocity), as a ground station on hardware must.
//
// Velocity: per axis a two-state (position, velocity) Kalman filter with a white-noise
// acceleration model. Each pose updates it with the position, weighted by the mocap noise;
// between poses it predicts with the estimated velocity. In steady state at 100 Hz with
// 0.5 mm noise and the default density of 0.15 m/s^2/sqrt(s) this is an alpha-beta filter
// with alpha = 0.54, beta = 0.20; on the paper's lemniscate the velocity error is about
// 3 cm/s rms (noise and lag balanced: a larger density is noisier, a smaller one lags). Attitude:
// the ZYX Euler angles of the latest pose (mocap attitude is precise; the model's attitude state is
// the measured one). `state_at(t)` extrapolates the position to the solve time with the estimated
// velocity (covering the capture-to-solve delay when poses carry their capture time).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "runtime/ground/mpc/model.h"

namespace crazysim::rt::mpc {

// Read-only filter settings.
struct PoseFilterConfig {
  double position_noise_m = 0.5e-3;  // std dev of one mocap position per axis
  double accel_density_mps2 = 0.15;  // unmodelled acceleration, m/s^2 per sqrt(Hz)
};

class PoseFilter {
 public:
  explicit PoseFilter(const PoseFilterConfig& config) : config_(config) {}

  // One pose, captured at t_s. Poses older than the latest are ignored.
  void add_pose(double t_s, const Eigen::Vector3d& position_m, const Eigen::Quaterniond& attitude);

  bool ready() const { return have_; }
  // The model state (p, v, roll, pitch, yaw) at t_s >= the latest pose.
  State state_at(double t_s) const;

  Eigen::Vector3d position_m() const { return p_; }
  Eigen::Vector3d velocity_mps() const { return v_; }
  void reset() { have_ = false; }

 private:
  PoseFilterConfig config_;
  bool have_ = false;
  double t_s_ = 0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_ = Eigen::Vector3d::Zero();
  Eigen::Matrix2d P_ = Eigen::Matrix2d::Identity();  // same covariance for every axis
};

// Roll, pitch, yaw (ZYX) of a body-to-world rotation.
Eigen::Vector3d euler_zyx(const Eigen::Quaterniond& q);

}  // namespace crazysim::rt::mpc
