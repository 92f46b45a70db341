// One drone's ground-station MPC as the ground station runs it: motion-capture poses in,
// legacy attitude setpoints out, at the configured rate on integer sim time. The first
// command is preceded by a zero-thrust setpoint (the firmware keeps thrust locked until
// one arrives); the end sends notifySetpointsStop so that a following high-level command
// (land) is obeyed. Decentralized: each drone has its own follower and solver.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crtp.h"
#include "runtime/ground/follower.h"
#include "runtime/ground/mpc/pose_filter.h"
#include "runtime/ground/mpc/rpyt.h"
#include "runtime/ground/mpc/solver.h"
#include "runtime/ground/trajectory.h"

namespace crazysim::rt::mpc {

// Read-only configuration of one follower.
struct FollowerConfig {
  MpcConfig mpc;
  double rate_hz = 100;  // control rate
  ThrustMapConfig thrust_map;
  PoseFilterConfig pose_filter;
  double max_yaw_rate_rps = 3.5;  // clamp of the yaw rate derived from the yaw command
  // Time constant of the yaw-rate command: the rate sent is (yaw_c - yaw) / max(tau_yaw,
  // this). The firmware integrates a legacy yaw rate into a desired yaw that its yaw attitude
  // loop tracks in about 1/6 s (pid_attitude.yaw_kp = 6), so the ground's proportional yaw
  // loop must be slower than that: with the paper's 0.08 s it settles into a +-19 deg,
  // 1.2 Hz yaw oscillation (measured, with either estimator); 0.15 s still oscillates at
  // 50 ms of radio latency, 0.3 s does not (docs/paper.md).
  double yaw_response_tau_s = 0.3;
  // Offset-free tracking: the acceleration the model does not explain (measured minus
  // predicted from the thrust sent and the measured attitude), low-passed with this time
  // constant, is added to the model and to the reference's thrust at every solve. Without
  // it a thrust map 1 % off (the simulated drone hovers at 1 % less PWM than the firmware's
  // map predicts) leaves a height offset of 1 % of g over the MPC's height stiffness: 0.25 m
  // with a 0.2 s horizon, 2.6 cm with 1 s (tutorials/lab8-ground-mpc/INSTRUCTOR.md).
  // 0: off (the paper's MPC).
  double disturbance_tau_s = 1.0;
  double max_disturbance_mps2 = 2.0;  // per axis: a bound on what the estimate may reach
};

// Counters for reports.
struct FollowerStats {
  int solves = 0;
  int failed_solves = 0;    // non-finite solutions (a hover command went out instead)
  int skipped_no_pose = 0;  // control periods without any pose yet
  double max_cost = 0;
};

class MpcFollower : public Follower {
 public:
  // Follows `trajectory` (time 0 = `start`) until `end` (0 = never; the caller stops it).
  MpcFollower(const FollowerConfig& config, std::shared_ptr<const Trajectory> trajectory,
              dsl::SimTime start, dsl::SimTime end);

  // A motion-capture pose of this drone, captured at `t`.
  void add_pose(dsl::SimTime t, const Eigen::Vector3d& position_m,
                const Eigen::Quaterniond& attitude) override;

  // Call every tick: the packets due now, oldest first (usually none).
  std::vector<fw::CrtpPacket> tick(dsl::SimTime now) override;

  // Ends now (sends notifySetpointsStop at the next tick if it has not ended yet).
  void stop() override { stop_requested_ = true; }
  bool done() const override { return done_; }

  // The reference at `now`.
  TrajectoryPoint reference(dsl::SimTime now) const override;

  const FollowerStats& stats() const { return stats_; }
  const MpcSolution* last_solution() const {
    return have_solution_ ? &solver_.solve_result() : nullptr;
  }
  const FollowerConfig& config() const { return config_; }
  // The current estimate of the unmodelled acceleration (world, m/s^2).
  const Eigen::Vector3d& disturbance() const { return disturbance_; }

 private:
  FollowerConfig config_;
  std::shared_ptr<const Trajectory> trajectory_;
  dsl::SimTime start_, end_, period_us_, next_ = 0;
  MpcSolver solver_;
  PoseFilter filter_;
  FollowerStats stats_;
  bool unlocked_ = false, done_ = false, stop_requested_ = false, have_solution_ = false;
  dsl::SimTime last_solve_ = 0;
  Eigen::Vector3d disturbance_ = Eigen::Vector3d::Zero();
  State last_x0_ = State::Zero();
  double last_thrust_mps2_ = 0;  // the collective thrust sent at the previous solve
};

}  // namespace crazysim::rt::mpc
