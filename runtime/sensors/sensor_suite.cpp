#include "runtime/sensors/sensor_suite.h"

#include <algorithm>

namespace crazysim::rt {

SensorSuite::SensorSuite(const dsl::WorldSpec& world, std::uint64_t seed, int drone, bool flow_deck)
    : floor_(world.ground),
      imu_(world.sensor_noise, seed, drone),
      baro_(world.sensor_noise, seed, drone) {
  for (const dsl::Box& b : world.obstacles) {
    Aabb a;
    a.min_m = {std::min(b.min_m.x, b.max_m.x), std::min(b.min_m.y, b.max_m.y),
               std::min(b.min_m.z, b.max_m.z)};
    a.max_m = {std::max(b.min_m.x, b.max_m.x), std::max(b.min_m.y, b.max_m.y),
               std::max(b.min_m.z, b.max_m.z)};
    obstacles_.push_back(a);
  }
  if (flow_deck) flow_.emplace(world.sensor_noise, seed, drone);
}

void SensorSuite::sample(std::uint64_t tick, const DroneTruth& truth, fw::SensorInput& out) {
  imu_.sample(truth, out);
  baro_.sample(tick, truth, out);
  if (flow_) {
    flow_->sample(tick, truth, floor_, obstacles_, out);
  } else {
    out.tof_fresh = out.flow_fresh = false;
  }
  out.vbat_v = static_cast<float>(truth.battery_v);
}

}  // namespace crazysim::rt
