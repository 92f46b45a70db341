// The Multi-ranger deck: five VL53L1x time-of-flight sensors on top of the drone, looking
// along the body's +x (front), -x (back), +y (left), -y (right) and +z (up). multiranger.c
// reads all five every 100 ms; each sees the nearest surface of the world's geometry
// (obstacles, the room's walls and ceiling; not other drones) within its 27 deg field of
// view (the floor only along its axis, as a tilted drone's front sensor sees it), up to 4 m, with
// the ToF noise of the flow deck's sensor (the same chip). Beyond range, or nothing in view: +inf,
// which the firmware logs as its invalid reading (32767 mm).
#pragma once

#include <cstdint>

#include "firmware/drone.h"
#include "runtime/random/random_stream.h"
#include "runtime/world/geometry.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

struct MultirangerConfig {
  int period_ticks = 100;        // 10 Hz
  double max_range_m = 4.0;      // the VL53L1x's long-distance mode
  double half_fov_rad = 0.2356;  // 13.5 deg: the sensor's 27 deg field of view
  double noise_m = 0.002;        // std dev: this plus ...
  double noise_per_m = 0.005;    // ... this times the range
};

class Multiranger {
 public:
  Multiranger(bool noise, std::uint64_t seed, int drone, const MultirangerConfig& config = {});

  // On its ticks sets ranges_fresh and ranges_m of `out` (front, back, left, right, up);
  // clears ranges_fresh between them.
  void sample(std::uint64_t tick, const DroneTruth& truth, const Geometry& geometry,
              fw::SensorInput& out);

  // The nearest surface within the field of view of a sensor at `truth`'s centre looking
  // along `axis_body` (a unit vector in the body frame), m; +inf if none. The field of view
  // is sampled by its axis and eight rays on its edge.
  static double range_in_view(const DroneTruth& truth, const Eigen::Vector3d& axis_body,
                              const Geometry& geometry, double half_fov_rad);

 private:
  bool noise_;
  MultirangerConfig config_;
  RandomStream rng_;
};

}  // namespace crazysim::rt
