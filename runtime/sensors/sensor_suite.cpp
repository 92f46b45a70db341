#include "runtime/sensors/sensor_suite.h"

#include <algorithm>

namespace crazysim::rt {

SensorSuite::SensorSuite(const dsl::WorldSpec& world, std::uint64_t seed, int drone,
                         const SensorDecks& decks)
    : geometry_(geometry_of(world)),
      imu_(world.sensor_noise, seed, drone),
      baro_(world.sensor_noise, seed, drone) {
  if (decks.flow) flow_.emplace(world.sensor_noise, seed, drone);
  if (decks.zranger) {
    FlowDeckConfig tof_only;
    tof_only.flow_period_ticks = 0;
    flow_.emplace(world.sensor_noise, seed, drone, tof_only);
  }
  if (decks.multiranger) multiranger_.emplace(world.sensor_noise, seed, drone);
}

void SensorSuite::sample(std::uint64_t tick, const DroneTruth& truth, fw::SensorInput& out) {
  imu_.sample(truth, out);
  baro_.sample(tick, truth, out);
  if (flow_) {
    flow_->sample(tick, truth, geometry_, out);
  } else {
    out.tof_fresh = out.flow_fresh = false;
  }
  if (multiranger_) {
    multiranger_->sample(tick, truth, geometry_, out);
  } else {
    out.ranges_fresh = false;
  }
  out.vbat_v = static_cast<float>(truth.battery_v);
}

}  // namespace crazysim::rt
