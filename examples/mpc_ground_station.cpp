// The paper's architecture as an external program: a ground station that runs one MPC per
// drone (decentralized, the same controller as `follow(.., by: mpc(..))`) against
// `crazysim serve` over UDP with the C++ client, as the authors' ROS 2 nodes did through
// Crazyswarm2 and cflib. Each drone's pose comes back as a 100 Hz log block of its state
// estimate (position and attitude; the MPC estimates velocity from the positions itself);
// commands go out as legacy attitude setpoints (zero thrust first, to unlock; then roll,
// pitch, yaw rate and thrust PWM at 100 Hz), and notifySetpointsStop before landing.
//
//   crazysim serve examples/mpc_ground_station.scn &   # prints udp://127.0.0.1:19850 ...
//   example_mpc_ground_station --drones 2 --seconds 20
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "runtime/client/crazyflie.h"
#include "runtime/ground/mpc/follower.h"

namespace mpc = crazysim::rt::mpc;
using crazysim::client::ClientError;
using crazysim::client::ClientOptions;
using crazysim::client::Crazyflie;
using crazysim::client::TocCache;
using crazysim::dsl::SimTime;

namespace {

using Clock = std::chrono::steady_clock;

// The latest pose of one drone, written by its client's receiver thread.
struct PoseSlot {
  std::mutex mutex;
  bool fresh = false;
  SimTime t_us = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Decentralized ground-station MPC over UDP against `crazysim serve`"};
  int drones = 1;
  int base_port = 19850;
  std::string host = "127.0.0.1";
  double seconds = 20, radius_m = 0.5;
  std::string shape = "circle";
  app.add_option("--drones", drones, "how many drones (ports base .. base + n - 1)");
  app.add_option("--base-port", base_port, "UDP port of the first drone");
  app.add_option("--host", host, "address of the server");
  app.add_option("--seconds", seconds, "how long to follow the trajectory");
  app.add_option("--shape", shape, "circle | lemniscate | tilted_circle");
  app.add_option("--radius", radius_m, "size of the shape, m");
  CLI11_PARSE(app, argc, argv);

  ClientOptions options;
  options.cache = std::make_shared<TocCache>();
  std::vector<std::unique_ptr<PoseSlot>> poses;
  std::vector<std::unique_ptr<Crazyflie>> fleet;
  for (int k = 0; k < drones; ++k) {
    poses.push_back(std::make_unique<PoseSlot>());
    fleet.push_back(std::make_unique<Crazyflie>(
        "udp://" + host + ":" + std::to_string(base_port + k), options));
  }
  std::vector<std::future<void>> connecting;
  for (auto& cf : fleet)
    connecting.push_back(std::async(std::launch::async, [&cf] { cf->connect(); }));
  try {
    for (auto& c : connecting) c.get();
  } catch (const ClientError& e) {
    std::fprintf(stderr, "mpc_ground_station: %s\n", e.what());
    return 1;
  }
  const auto t0 = Clock::now();
  auto now_us = [&] {
    return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0).count();
  };
  for (int k = 0; k < drones; ++k) {
    PoseSlot* slot = poses[k].get();
    fleet[k]->start_log_block({"stateEstimate.x", "stateEstimate.y", "stateEstimate.z",
                               "stateEstimate.roll", "stateEstimate.pitch", "stateEstimate.yaw"},
                              10, [slot, &now_us](std::uint32_t, const std::vector<double>& v) {
                                if (v.size() < 6) return;
                                const double d = M_PI / 180;
                                // The state estimate's pitch is in the firmware's legacy frame
                                // (sign inverted).
                                const Eigen::Quaterniond q =
                                    Eigen::AngleAxisd(v[5] * d, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-v[4] * d, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(v[3] * d, Eigen::Vector3d::UnitX());
                                std::lock_guard<std::mutex> lock(slot->mutex);
                                slot->fresh = true;
                                slot->t_us = now_us();
                                slot->position_m = {v[0], v[1], v[2]};
                                slot->attitude = q;
                              });
  }
  // Take off, then fly the shape around where each drone hovers.
  for (auto& cf : fleet) cf->takeoff(1.0, 2.0);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  crazysim::dsl::TrajectorySpec spec;
  spec.kind = shape == "lemniscate"      ? crazysim::dsl::TrajectorySpec::Kind::Lemniscate
              : shape == "tilted_circle" ? crazysim::dsl::TrajectorySpec::Kind::TiltedCircle
                                         : crazysim::dsl::TrajectorySpec::Kind::Circle;
  spec.radius_m = radius_m;
  spec.rise_m = 0.3;
  spec.omega_rps = 0.75;
  spec.ramp_per_s = 0.2;
  const SimTime start = now_us(), end = start + static_cast<SimTime>(seconds * 1e6);
  std::vector<std::unique_ptr<mpc::MpcFollower>> followers;
  for (int k = 0; k < drones; ++k) {
    Eigen::Vector3d here;
    {
      std::lock_guard<std::mutex> lock(poses[k]->mutex);
      here = poses[k]->position_m;
    }
    auto s = spec;
    // Centre the shape so that it starts where the drone hovers.
    const bool lemniscate = spec.kind == crazysim::dsl::TrajectorySpec::Kind::Lemniscate;
    s.offset_m = {here.x() - (lemniscate ? 0 : radius_m), here.y(), here.z()};
    mpc::FollowerConfig config;
    config.mpc.mass_kg = 0.029;  // the cf21 preset that `crazysim serve` flies
    followers.push_back(std::make_unique<mpc::MpcFollower>(
        config, std::make_shared<crazysim::rt::Trajectory>(s), start, end));
  }
  std::vector<double> sum2(drones, 0);
  std::vector<int> samples(drones, 0);
  // The control loop: every 10 ms of wall time, one solve per drone.
  for (SimTime t = start; t <= end + 10000; t += 10000) {
    std::this_thread::sleep_until(t0 + std::chrono::microseconds(t));
    for (int k = 0; k < drones; ++k) {
      PoseSlot& slot = *poses[k];
      {
        std::lock_guard<std::mutex> lock(slot.mutex);
        if (slot.fresh) followers[k]->add_pose(slot.t_us, slot.position_m, slot.attitude);
        if (slot.fresh && t > start + 5000000 && t < end) {
          const double e = (slot.position_m - followers[k]->reference(slot.t_us).position_m).norm();
          sum2[k] += e * e;
          ++samples[k];
        }
        slot.fresh = false;
      }
      for (const auto& p : followers[k]->tick(std::min(t, end))) fleet[k]->send(p);
    }
  }
  // The last tick sent notifySetpointsStop; a go_to hands each drone to the high-level
  // commander (this simulator's firmware, after notifySetpointsStop, obeys takeoff or go_to
  // but refuses a land), then it lands.
  for (auto& cf : fleet) cf->go_to(0, 0, 0, 0, 1.0, /*relative=*/true);
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  for (auto& cf : fleet) cf->land(0.0, 2.5);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  for (int k = 0; k < drones; ++k) {
    const auto& st = followers[k]->stats();
    std::printf("drone %d: %d solves (%d failed), rms tracking error %.3f m after the first 5 s\n",
                k + 1, st.solves, st.failed_solves,
                samples[k] ? std::sqrt(sum2[k] / samples[k]) : NAN);
  }
  return 0;
}
