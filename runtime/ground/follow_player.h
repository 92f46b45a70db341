// The ground station's `follow` commands. At a follow's time each target drone gets its own
// follower (decentralized: by mpc, one MPC per drone on its motion-capture poses; by
// stream, position setpoints at a rate); it ends at its `until`, at the end of a finite
// trajectory, or when another command for that drone fires (so that, e.g., a `land` is
// obeyed: notifySetpointsStop goes out first, in the same tick, and the radio keeps order).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/scenario.h"
#include "runtime/ground/follower.h"
#include "runtime/ground/mocap.h"
#include "runtime/ground/mpc/follower.h"
#include "runtime/radio/radio.h"

namespace crazysim::rt {

// What the ground station knows of each drone, to configure its MPC.
struct FollowDroneInfo {
  double mass_kg = 0.029;                // nominal mass (airframe preset or override)
  double thrust_max_per_motor_n = 0.12;  // the platform's THRUST_MAX
};

class FollowPlayer {
 public:
  // `base_dir` resolves relative polynomial CSV paths (the scenario's folder).
  FollowPlayer(const dsl::Scenario& scenario, const std::string& base_dir,
               const std::vector<FollowDroneInfo>& drones);
  ~FollowPlayer();

  // Follow commands this player cannot fly (bad trajectory, unsupported kind), located.
  const std::vector<dsl::Diagnostic>& diagnostics() const { return diagnostics_; }

  // A motion-capture pose of `drone` as the ground station receives it (captured at `t`).
  void add_pose(int drone, dsl::SimTime t, const Eigen::Vector3d& position_m,
                const Eigen::Quaterniond& attitude);
  // The motion-capture targets (radio ids and groups), to read packed broadcasts.
  void set_mocap_targets(const std::vector<MocapTarget>& targets) { mocap_targets_ = targets; }
  // A motion-capture packet the ground station sends: its poses go to the followers of the
  // drones it carries, stamped with their capture time (send time - mocap latency).
  void add_mocap(const MocapPacket& packet);

  // A downlink packet of `drone`.
  void receive(int drone, dsl::SimTime now, const fw::CrtpPacket& packet);

  // Starts and stops followers due by `now` and sends their packets. Call every tick,
  // before the timeline fires the tick's other commands.
  void tick(dsl::SimTime now, Radio& radio);

  // The reference position of `drone`'s active follow at `now`, if it follows one.
  std::optional<Eigen::Vector3d> reference(int drone, dsl::SimTime now) const;

  // Solve counters summed over every MPC follower so far (for reports).
  mpc::FollowerStats mpc_stats() const;

  // The follower configuration used for `drone` (tests, docs).
  mpc::FollowerConfig mpc_config(int drone, const dsl::Follow& f) const;

 private:
  const dsl::Scenario& scenario_;
  std::vector<FollowDroneInfo> drones_;
  std::vector<std::shared_ptr<const Trajectory>> trajectories_;  // per scenario trajectory
  std::vector<std::unique_ptr<Follower>> active_;                // per drone
  std::vector<mpc::FollowerStats> finished_stats_;
  struct Pose {
    bool valid = false;
    dsl::SimTime t = 0;
    Eigen::Vector3d position_m;
    Eigen::Quaterniond attitude;
  };
  std::vector<Pose> latest_pose_;
  std::vector<MocapTarget> mocap_targets_;
  // Onboard follows, prepared when the scenario is read: per timeline command, the pieces,
  // and per (command, drone) the trajectory id and memory offset.
  struct OnboardPlan {
    std::size_t command = 0;
    int drone = 0;
    std::uint8_t id = 0;
    std::uint32_t offset = 0;
  };
  std::vector<std::vector<PolyPiece>> onboard_pieces_;  // per timeline command
  std::vector<OnboardPlan> onboard_plans_;
  int onboard_failures_ = 0;

 public:
  // Onboard follows whose upload or definition failed.
  int onboard_failures() const {
    return onboard_failures_;
  }  // per drone: handed to a follower when it starts
  std::vector<dsl::Diagnostic> diagnostics_;
  std::size_t next_ = 0;  // next timeline command to look at
};

}  // namespace crazysim::rt
