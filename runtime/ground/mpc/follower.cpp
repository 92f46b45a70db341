#include "runtime/ground/mpc/follower.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt::mpc {

MpcFollower::MpcFollower(const FollowerConfig& config, std::shared_ptr<const Trajectory> trajectory,
                         dsl::SimTime start, dsl::SimTime end)
    : config_(config),
      trajectory_(std::move(trajectory)),
      start_(start),
      end_(end),
      period_us_(std::max<dsl::SimTime>(1, std::llround(1e6 / config.rate_hz))),
      next_(start),
      solver_(config.mpc),
      filter_(config.pose_filter) {}

void MpcFollower::add_pose(dsl::SimTime t, const Eigen::Vector3d& position_m,
                           const Eigen::Quaterniond& attitude) {
  filter_.add_pose(dsl::time_to_seconds(t), position_m, attitude);
}

TrajectoryPoint MpcFollower::reference(dsl::SimTime now) const {
  return trajectory_->at(dsl::time_to_seconds(now - start_));
}

std::vector<fw::CrtpPacket> MpcFollower::tick(dsl::SimTime now) {
  std::vector<fw::CrtpPacket> out;
  if (done_) return out;
  if (stop_requested_ || (end_ > 0 && now >= end_)) {
    done_ = true;
    if (unlocked_) out.push_back(notify_setpoints_stop());
    return out;
  }
  if (now < next_) return out;
  // Multi-rate on integer ticks: the next period is counted from the start, never summed.
  while (next_ <= now) next_ += period_us_;
  if (!filter_.ready()) {
    ++stats_.skipped_no_pose;
    return out;
  }
  const double t = dsl::time_to_seconds(now - start_);
  State x0 = filter_.state_at(dsl::time_to_seconds(now));
  const double elapsed = have_solution_ ? dsl::time_to_seconds(now - last_solve_) : 0;
  if (have_solution_ && elapsed > 0 && config_.disturbance_tau_s > 0) {
    // What the model predicted for the last interval (the thrust sent, along the measured
    // thrust axis, averaged over the interval) against what the velocity did.
    const Eigen::Vector3d axis = 0.5 * (thrust_axis(last_x0_[6], last_x0_[7], last_x0_[8]) +
                                        thrust_axis(x0[6], x0[7], x0[8]));
    Eigen::Vector3d predicted = axis * last_thrust_mps2_;
    predicted.z() -= config_.mpc.model.gravity_mps2;
    const Eigen::Vector3d measured = (x0.segment<3>(3) - last_x0_.segment<3>(3)) / elapsed;
    const double k = std::min(1.0, elapsed / config_.disturbance_tau_s);
    disturbance_ += k * (measured - predicted - disturbance_);
    const double m = config_.max_disturbance_mps2;
    disturbance_ = disturbance_.cwiseMax(-m).cwiseMin(m);
  }
  const MpcReference ref = make_reference(*trajectory_, t, config_.mpc, disturbance_);
  // The measured yaw, unwrapped to within half a turn of the reference yaw.
  const double yaw_ref = ref.inputs[0][2];
  x0[8] = yaw_ref + std::remainder(x0[8] - yaw_ref, 2 * M_PI);
  const MpcSolution& sol = solver_.solve(x0, ref, elapsed);
  have_solution_ = true;
  last_solve_ = now;
  ++stats_.solves;
  Input u = sol.inputs[0];
  if (!sol.ok) {
    // Numerical trouble: level attitude at hover thrust, and count it.
    ++stats_.failed_solves;
    u << 0, 0, yaw_ref, config_.mpc.model.gravity_mps2;
  }
  stats_.max_cost = std::max(stats_.max_cost, sol.cost);
  last_x0_ = x0;
  last_thrust_mps2_ = u[3];
  const double yaw_tau_s = std::max(config_.mpc.model.tau_yaw_s, config_.yaw_response_tau_s);
  const double yaw_rate =
      std::clamp((u[2] - x0[8]) / yaw_tau_s, -config_.max_yaw_rate_rps, config_.max_yaw_rate_rps);
  const std::uint16_t pwm = thrust_to_pwm(u[3] * config_.mpc.mass_kg, config_.thrust_map);
  if (!unlocked_) {
    out.push_back(cflib_setpoint(0, 0, 0, 0));  // unlocks the thrust
    unlocked_ = true;
  }
  out.push_back(attitude_setpoint(u[0], u[1], yaw_rate, pwm));
  return out;
}

}  // namespace crazysim::rt::mpc
