// Test helper: one drone's firmware and physics in lock-step (no radio, no ground station,
// no monitors), for tests of ground-station pieces against the real flight stack.
#pragma once

#include <memory>

#include "firmware/crazyflie.h"
#include "runtime/sensors/imu.h"
#include "runtime/sensors/perfect_pose.h"
#include "runtime/world/world.h"

namespace crazysim::rt::test_support {

struct OneDroneBench {
  std::unique_ptr<World> world;
  std::unique_ptr<fw::Crazyflie> cf;
  std::unique_ptr<Imu> imu;
  dsl::SimTime now = 0;

  explicit OneDroneBench(const Eigen::Vector3d& start = Eigen::Vector3d::Zero()) {
    dsl::WorldSpec spec;
    spec.sensor_noise = false;
    DroneBodyConfig body;
    body.position_m = start;
    world = std::make_unique<World>(spec, std::vector<DroneBodyConfig>{body}, 1);
    fw::PlatformConfig pc;  // perfect positioning: Kalman on the true pose at 100 Hz
    pc.estimator = fw::BootEstimator::Kalman;
    pc.perfect_pose_to_estimator = true;
    cf = std::make_unique<fw::Crazyflie>(pc);
    imu = std::make_unique<Imu>(false, 1, 0);
  }
  // One 1 ms tick: the firmware with perfect positioning (the true pose to Kalman), then
  // physics.
  void tick() {
    const DroneTruth& t = world->truth(0);
    fw::SensorInput s;
    imu->sample(t, s);
    s.baro_fresh = now % 20000 == 0;
    s.baro_asl_m = static_cast<float>(t.position_m.z());
    s.vbat_v = static_cast<float>(t.battery_v);
    cf->set_true_pose(perfect_pose(t));
    cf->tick(s);
    world->begin_tick(now);
    world->set_motor_pwm(0, cf->motor_pwm());
    for (int p = 0; p < world->partition_count(); ++p) world->step_partition(p);
    world->end_tick();
    now += World::kStep;
  }
  const DroneTruth& truth() const { return world->truth(0); }
};

}  // namespace crazysim::rt::test_support
