// The value of an expectation's signal at one tick, from the fleet's observations: what
// each signal of dsl::SignalKind measures (docs/scenario-language.md, "Expectations").
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/monitor/closest_pair.h"
#include "runtime/monitor/observation.h"

namespace crazysim::rt {

// A numeric value (NaN: no value) and the drones it is of (b: the other of a pair).
struct SignalSample {
  double value = DroneObservation::kNoValue;
  int a = -1, b = -1;
};

// Signed distance from p to the surface of box b: positive inside (to the nearest face),
// negative outside (minus the distance to the box), 0 on the surface.
double signed_inside_m(const dsl::Box& b, const Eigen::Vector3d& p);

// Signals of one drone (and `other`, for distance). `slot`: the signal's firmware variable
// in DroneObservation::values, -1 when it reads none.
SignalSample drone_signal(const dsl::Signal& s, const std::vector<DroneObservation>& drones,
                          int drone, int other, int slot);

// A true/false signal's robustness (+1 / -1, or the signed distance for a box).
double bool_signal(const dsl::Signal& s, const DroneObservation& d);

// Signals of a set: the smallest distance over its pairs (+inf, no pair, with fewer than two).
class SetSignal {
 public:
  SignalSample sample(const dsl::Signal& s, const std::vector<DroneObservation>& drones);

 private:
  ClosestPairFinder closest_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<int> members_;
  std::vector<std::pair<double, int>> heights_;
};

}  // namespace crazysim::rt
