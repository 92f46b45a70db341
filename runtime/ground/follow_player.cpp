#include "runtime/ground/follow_player.h"

#include <algorithm>
#include <type_traits>

#include "runtime/ground/mocap_poses.h"
#include "runtime/ground/onboard_follower.h"
#include "runtime/ground/stream_follower.h"

namespace crazysim::rt {
namespace {

// Commands that take over a drone's flight and so end its follow. Params and faults do not.
bool takes_over(const dsl::CommandBody& body) {
  return !std::holds_alternative<dsl::SetParam>(body) && !std::holds_alternative<dsl::Fault>(body);
}

}  // namespace

FollowPlayer::FollowPlayer(const dsl::Scenario& scenario, const std::string& base_dir,
                           const std::vector<FollowDroneInfo>& drones)
    : scenario_(scenario), drones_(drones) {
  drones_.resize(scenario.drones.size());
  active_.resize(scenario.drones.size());
  latest_pose_.resize(scenario.drones.size());
  trajectories_.resize(scenario.trajectories.size());
  std::vector<bool> used(scenario.trajectories.size(), false);
  auto error = [&](const dsl::SourceRange& where, const std::string& msg, const std::string& help) {
    dsl::Diagnostic d;
    d.file = scenario.file;
    d.where = where;
    d.message = msg;
    d.help = help;
    diagnostics_.push_back(std::move(d));
  };
  for (const auto& c : scenario.timeline) {
    const auto* f = std::get_if<dsl::Follow>(&c.body);
    if (!f) continue;
    if (f->trajectory < 0 || f->trajectory >= static_cast<int>(scenario.trajectories.size())) {
      error(c.where, "follow names no trajectory", "");
      continue;
    }
    if (f->by == dsl::Follow::By::Mpc && (f->steps < 1 || !(f->horizon_s > 0) || !(f->rate_hz > 0)))
      error(c.where, "mpc needs a positive horizon, steps and rate", "");
    if (f->by == dsl::Follow::By::Stream && !(f->rate_hz > 0))
      error(c.where, "stream needs a positive rate", "");
    used[f->trajectory] = true;
  }
  for (std::size_t i = 0; i < scenario.trajectories.size(); ++i) {
    if (!used[i]) continue;
    try {
      trajectories_[i] = std::make_shared<Trajectory>(scenario.trajectories[i], base_dir);
    } catch (const TrajectoryError& e) {
      error(scenario.trajectories[i].where, e.what(),
            "a polynomial file holds one piece per line: duration, then 8 coefficients each for "
            "x, y, z and yaw");
    }
  }
  // Onboard follows: the pieces each uploads and where they go in each drone's memory.
  constexpr std::uint32_t kMemoryBytes = 4096, kPieceBytes = 132;
  std::vector<std::uint32_t> memory_used(scenario.drones.size(), 0);
  std::vector<std::uint8_t> next_id(scenario.drones.size(), 1);
  onboard_pieces_.resize(scenario.timeline.size());
  for (std::size_t k = 0; k < scenario.timeline.size(); ++k) {
    const dsl::Command& c = scenario.timeline[k];
    const auto* f = std::get_if<dsl::Follow>(&c.body);
    if (!f || f->by != dsl::Follow::By::Onboard || f->trajectory < 0 ||
        f->trajectory >= static_cast<int>(trajectories_.size()) || !trajectories_[f->trajectory])
      continue;
    const Trajectory& traj = *trajectories_[f->trajectory];
    const double flight_s =
        f->until > c.time ? dsl::time_to_seconds(f->until - c.time) : traj.duration_s();
    if (!(flight_s > 0)) {
      error(c.where, "an onboard follow of a periodic trajectory needs `until`",
            "write `follow(circle(..), by: onboard, until: 20 s)`");
      continue;
    }
    onboard_pieces_[k] = pieces_for_onboard(traj, flight_s);
    const std::uint32_t bytes = kPieceBytes * static_cast<std::uint32_t>(onboard_pieces_[k].size());
    for (int d : c.targets) {
      if (d < 0 || d >= static_cast<int>(scenario.drones.size())) continue;
      if (memory_used[d] + bytes > kMemoryBytes || onboard_pieces_[k].size() > 255) {
        error(c.where,
              "the onboard trajectories of " + scenario.drones[d].name + " need " +
                  std::to_string(memory_used[d] + bytes) + " bytes; the trajectory memory holds " +
                  std::to_string(kMemoryBytes),
              "shorten the trajectory or use fewer onboard follows per drone");
        continue;
      }
      onboard_plans_.push_back({k, d, next_id[d]++, memory_used[d]});
      memory_used[d] += bytes;
    }
  }
}

FollowPlayer::~FollowPlayer() = default;

mpc::FollowerConfig FollowPlayer::mpc_config(int drone, const dsl::Follow& f) const {
  mpc::FollowerConfig c;
  c.rate_hz = f.rate_hz;
  c.mpc.horizon_s = f.horizon_s;
  c.mpc.steps = f.steps;
  c.mpc.model.gravity_mps2 = scenario_.world.gravity_mps2;
  if (f.tau_s > 0)
    c.mpc.model.tau_roll_s = c.mpc.model.tau_pitch_s = c.mpc.model.tau_yaw_s = f.tau_s;
  if (!f.offset_free) c.disturbance_tau_s = 0;
  c.mpc.mass_kg = drones_[drone].mass_kg;
  c.thrust_map.kind = mpc::ThrustMap::Firmware;
  c.thrust_map.thrust_max_per_motor_n = drones_[drone].thrust_max_per_motor_n;
  const auto& spec = scenario_.drones[drone];
  const dsl::PositioningSpec& pos = spec.positioning ? *spec.positioning : scenario_.positioning;
  c.pose_filter.position_noise_m = std::max(1e-4, pos.noise_m);
  return c;
}

void FollowPlayer::add_pose(int drone, dsl::SimTime t, const Eigen::Vector3d& position_m,
                            const Eigen::Quaterniond& attitude) {
  if (drone < 0 || drone >= static_cast<int>(active_.size())) return;
  latest_pose_[drone] = {true, t, position_m, attitude};
  if (active_[drone]) active_[drone]->add_pose(t, position_m, attitude);
}

void FollowPlayer::add_mocap(const MocapPacket& packet) {
  for (const MocapPose& pose : decode_mocap_packet(packet.packet)) {
    const MocapTarget* target = nullptr;
    for (const auto& t : mocap_targets_) {
      const bool match = pose.radio_id < 0
                             ? (packet.drone >= 0 && t.drone == packet.drone)
                             : (t.group == packet.group && t.radio_id == pose.radio_id);
      if (match) {
        target = &t;
        break;
      }
    }
    int drone = target ? target->drone : packet.drone;
    if (drone < 0 || drone >= static_cast<int>(active_.size())) continue;
    const dsl::SimTime latency = target ? dsl::seconds_to_time(target->spec.latency_s) : 0;
    // Position-only forms: keep the last attitude known (level if none).
    Eigen::Quaterniond q = pose.attitude;
    if (!pose.has_attitude)
      q = latest_pose_[drone].valid ? latest_pose_[drone].attitude : Eigen::Quaterniond::Identity();
    add_pose(drone, packet.send_time - latency, pose.position_m, q);
  }
}

void FollowPlayer::receive(int drone, dsl::SimTime now, const fw::CrtpPacket& packet) {
  if (drone >= 0 && drone < static_cast<int>(active_.size()) && active_[drone])
    active_[drone]->receive(now, packet);
}

void FollowPlayer::tick(dsl::SimTime now, Radio& radio) {
  auto flush = [&](int d) {
    Follower& f = *active_[d];
    for (const auto& p : f.tick(now)) radio.send_uplink(now, d, p);
    if (f.done()) {
      if (auto* m = dynamic_cast<mpc::MpcFollower*>(&f)) finished_stats_.push_back(m->stats());
      if (auto* o = dynamic_cast<OnboardFollower*>(&f)) onboard_failures_ += o->failed();
      active_[d].reset();
    }
  };
  const auto& cmds = scenario_.timeline;
  while (next_ < cmds.size() && cmds[next_].time <= now) {
    const std::size_t index = next_;
    const dsl::Command& c = cmds[next_++];
    if (!takes_over(c.body)) continue;
    const auto* f = std::get_if<dsl::Follow>(&c.body);
    for (int d : c.targets) {
      if (d < 0 || d >= static_cast<int>(active_.size())) continue;
      if (active_[d]) {
        active_[d]->stop();
        flush(d);
      }
      if (!f || f->trajectory < 0 || f->trajectory >= static_cast<int>(trajectories_.size()))
        continue;
      const auto& traj = trajectories_[f->trajectory];
      if (!traj) continue;
      dsl::SimTime end = f->until;
      if (end == 0 && traj->duration_s() > 0)
        end = c.time + dsl::seconds_to_time(traj->duration_s());
      if (f->by == dsl::Follow::By::Mpc)
        active_[d] = std::make_unique<mpc::MpcFollower>(mpc_config(d, *f), traj, c.time, end);
      else if (f->by == dsl::Follow::By::Stream)
        active_[d] = std::make_unique<StreamFollower>(traj, f->rate_hz, c.time, end);
      else
        for (const OnboardPlan& plan : onboard_plans_)
          if (plan.command == index && plan.drone == d)
            active_[d] = std::make_unique<OnboardFollower>(traj, onboard_pieces_[index], plan.id,
                                                           plan.offset, c.time);
      const Pose& pose = latest_pose_[d];
      if (active_[d] && pose.valid) active_[d]->add_pose(pose.t, pose.position_m, pose.attitude);
    }
  }
  for (std::size_t d = 0; d < active_.size(); ++d)
    if (active_[d]) flush(static_cast<int>(d));
}

std::optional<Eigen::Vector3d> FollowPlayer::reference(int drone, dsl::SimTime now) const {
  if (drone < 0 || drone >= static_cast<int>(active_.size()) || !active_[drone]) return {};
  return active_[drone]->reference(now).position_m;
}

mpc::FollowerStats FollowPlayer::mpc_stats() const {
  mpc::FollowerStats sum;
  auto add = [&](const mpc::FollowerStats& s) {
    sum.solves += s.solves;
    sum.failed_solves += s.failed_solves;
    sum.skipped_no_pose += s.skipped_no_pose;
    sum.max_cost = std::max(sum.max_cost, s.max_cost);
  };
  for (const auto& s : finished_stats_) add(s);
  for (const auto& f : active_)
    if (auto* m = dynamic_cast<const mpc::MpcFollower*>(f.get())) add(m->stats());
  return sum;
}

}  // namespace crazysim::rt
