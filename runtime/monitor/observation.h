// What the monitors see of each drone after a tick: true state plus the few facts
// (reference, landed, flying, the estimate, the radio, firmware variables) that signals
// need. SI units outside `values` (which are in the firmware's own units).
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

namespace crazysim::rt {

struct DroneObservation {
  static constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  // The change of the true velocity over the last tick, divided by the tick; NaN at t = 0.
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Constant(kNoValue);
  double tilt_rad = 0;  // angle between body z and world z
  double yaw_rad = 0;   // heading of the body x axis, in (-pi, pi]
  double battery_v = 0;
  bool landed = true;  // resting on the ground
  bool crashed = false;
  bool flying = false;         // motors running
  bool has_reference = false;  // a follow/go_to reference is active
  Eigen::Vector3d reference_m = Eigen::Vector3d::Zero();
  // The firmware's position estimate (stateEstimate.x/y/z), m.
  Eigen::Vector3d estimate_m = Eigen::Vector3d::Zero();
  // The signed distance from the centre of mass to the nearest obstacle or room surface
  // (runtime/world/geometry.h, the floor not counted); +inf in a world without any, and
  // when no expectation reads it (it is computed only then).
  double clearance_m = std::numeric_limits<double>::infinity();
  // The descent speed (positive down, m/s) at the drone's latest touchdown: the first tick on
  // the floor after a flight above 5 cm (a landing, the fall after a kill, a crash; bounces
  // are not touchdowns of their own), the larger of that tick's and the tick before's; NaN
  // before the first one.
  double touchdown_speed_mps = kNoValue;
  // The radio: the latency of the latest uplink packet delivered to the drone (s, NaN before
  // the first) and the share of uplink packets sent to it so far that were lost (0 before
  // any was sent).
  double uplink_latency_s = kNoValue;
  double uplink_loss = 0;
  // The firmware log variables and params the run's expectations read, in the order of
  // ObservedVariables (NaN where the drone's firmware has no such name).
  std::vector<double> values;
};

// The firmware variables a run samples into DroneObservation::values: the union of what
// its expectations read, each once. `param` false: a log variable.
struct ObservedVariable {
  std::string name;  // "group.name"
  bool param = false;
  bool operator==(const ObservedVariable& o) const { return name == o.name && param == o.param; }
};
using ObservedVariables = std::vector<ObservedVariable>;

}  // namespace crazysim::rt
