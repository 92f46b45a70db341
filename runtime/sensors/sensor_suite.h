// All the sensors of one drone, sampled once per 1 ms tick after the physics step into
// the firmware's SensorInput: IMU (1 kHz), barometer (50 Hz), the decks fitted (flow deck:
// ToF 40 Hz, flow 100 Hz; Z-ranger: ToF 40 Hz; Multi-ranger: five ranges at 10 Hz) and the
// battery voltage. Noise follows WorldSpec.sensor_noise.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crazyflie.h"
#include "runtime/sensors/barometer.h"
#include "runtime/sensors/flow_deck.h"
#include "runtime/sensors/imu.h"
#include "runtime/sensors/multiranger.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

// The decks a drone carries that sense something.
struct SensorDecks {
  bool flow = false;         // the Flow deck v2 (ToF and flow, under the drone)
  bool zranger = false;      // the Z-ranger v2 (the flow deck's ToF alone)
  bool multiranger = false;  // the Multi-ranger (five ToF, on top)
};

class SensorSuite {
 public:
  SensorSuite(const dsl::WorldSpec& world, std::uint64_t seed, int drone, const SensorDecks& decks);

  // The sample the firmware reads at `tick` (ms since boot), from the truth after the
  // last physics step.
  void sample(std::uint64_t tick, const DroneTruth& truth, fw::SensorInput& out);

 private:
  Geometry geometry_;
  Imu imu_;
  Barometer baro_;
  std::optional<FlowDeck> flow_;  // the flow deck or the Z-ranger
  std::optional<Multiranger> multiranger_;
};

}  // namespace crazysim::rt
