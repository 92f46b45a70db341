// Online evaluation of one expectation: each tick the predicate's robustness (how far
// from failing, in its unit; positive = holds) is computed over the drones it names,
// then folded over the window by its temporal operator (always = min, eventually =
// max). Aggregates (rms, max, mean) accumulate over the window and are judged at its end.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/monitor/closest_pair.h"
#include "runtime/monitor/expectation_result.h"
#include "runtime/monitor/observation.h"

namespace crazysim::rt {

class ExpectationMonitor {
 public:
  ExpectationMonitor(const dsl::Expectation& expectation, dsl::SimTime run_end,
                     const std::vector<std::string>& drone_names);

  // Observes the fleet at time t (called in increasing t).
  void observe(dsl::SimTime t, const std::vector<DroneObservation>& drones);

  // The verdict, margin and worst point so far (final after the last observation).
  ExpectationResult result() const;

 private:
  // Robustness of a predicate node at the current instant, with the drones that set it.
  struct Value {
    double r = std::numeric_limits<double>::infinity();  // +inf: nothing to judge (vacuous)
    int a = -1, b = -1;                                  // the drone (or pair) that set it
  };
  struct Accumulator {  // per aggregate node, per drone
    std::vector<double> sum, sum_sq, max;
    std::vector<long> n;
  };

  Value evaluate(const dsl::Predicate& p, const std::vector<DroneObservation>& drones,
                 int& acc_index, bool accumulate);
  void collect_accumulators(const dsl::Predicate& p);

  const dsl::Expectation& exp_;
  std::vector<std::string> names_;
  dsl::SimTime from_, to_;
  bool has_aggregate_ = false;
  std::vector<Accumulator> accumulators_;
  ClosestPairFinder closest_;            // separation, O(N) per tick
  std::vector<Eigen::Vector3d> points_;  // scratch: the positions of a separation's drones
  bool any_sample_ = false;
  bool held_at_first_ = false;  // the first judged instant already satisfied it
  double first_time_s_ = 0;
  double folded_;  // min (always) or max (eventually) of robustness
  double folded_time_s_ = 0;
  std::vector<int> folded_drones_;
  std::vector<std::pair<double, double>> trace_;
  dsl::SimTime trace_every_;
  dsl::SimTime next_trace_ = 0;
};

}  // namespace crazysim::rt
