// What the monitors see of each drone after a tick: true state plus the few facts
// (reference, landed, flying) that signals need. SI units.
#pragma once

#include <Eigen/Dense>

namespace crazysim::rt {

struct DroneObservation {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  double tilt_rad = 0;  // angle between body z and world z
  double battery_v = 0;
  bool landed = true;  // resting on the ground
  bool crashed = false;
  bool flying = false;         // motors running
  bool has_reference = false;  // a follow/go_to reference is active
  Eigen::Vector3d reference_m = Eigen::Vector3d::Zero();
};

}  // namespace crazysim::rt
