// Online evaluation of one expectation: each tick the predicate's robustness (how far
// from failing, in its unit; positive = holds) is computed drone by drone (see
// predicate_plan.h for how a predicate ranges over a fleet), and each drone's value is
// folded over the window by the temporal operator (always = min, eventually = max); the
// verdict is then "for every drone" (or "for some drone" of `some(cf)`). Aggregates (rms,
// max, mean) accumulate per drone over the window and are judged at its end.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/monitor/closest_pair.h"
#include "runtime/monitor/expectation_result.h"
#include "runtime/monitor/observation.h"
#include "runtime/monitor/predicate_plan.h"

namespace crazysim::rt {

class ExpectationMonitor {
 public:
  ExpectationMonitor(const dsl::Expectation& expectation, dsl::SimTime run_end,
                     const std::vector<std::string>& drone_names);

  // Empty when the expectation can be judged; else why not (the run reports it as an error).
  const std::string& problem() const { return plan_.problem(); }

  // Observes the fleet at time t (called in increasing t).
  void observe(dsl::SimTime t, const std::vector<DroneObservation>& drones);

  // The verdict, margin and worst point so far (final after the last observation).
  ExpectationResult result() const;

 private:
  // The robustness of one node for one drone (or pair), with who set it and when.
  struct Cell {
    double r = std::numeric_limits<double>::quiet_NaN();    // NaN: no value now
    int a = -1, b = -1;                                     // the drone (or pair) that set it
    double t_s = std::numeric_limits<double>::quiet_NaN();  // NaN: now (aggregates: worst sample)
    bool zero_holds = true;  // a robustness of exactly 0 holds (`<=`, `>=`, inside)
  };
  struct Accumulator {  // per aggregate leaf, per drone
    std::vector<double> sum, sum_sq, max, min, t_max_s, t_min_s;
    std::vector<int> max_a, max_b, min_a, min_b;
    std::vector<long> n;
  };

  void evaluate(int node, const std::vector<DroneObservation>& drones, double now_s);
  void leaf(int node, const std::vector<DroneObservation>& drones, double now_s);
  void separation_leaf(int node, const std::vector<DroneObservation>& drones);
  Cell reduce(const std::vector<Cell>& cells, bool take_min) const;
  // A child's value for a slot of its parent's domain (its only value once reduced).
  const Cell& value_at(int node, std::size_t slot) const;
  bool reduces_by_min(int node) const;
  static bool holds(const Cell& c);

  const dsl::Expectation& exp_;
  PredicatePlan plan_;
  std::vector<std::string> names_;
  dsl::SimTime from_, to_;
  std::vector<Accumulator> accumulators_;
  std::vector<std::vector<Cell>> values_;  // per plan node: its value per slot of its domain
  ClosestPairFinder closest_;              // separation, O(N) per tick
  std::vector<Eigen::Vector3d> points_;    // scratch: the positions of a separation's drones
  bool any_sample_ = false;
  bool held_at_first_ = false;  // the first judged instant already satisfied it
  double first_time_s_ = 0;
  // The temporal fold, per slot of the root's domain (one slot when it has none).
  std::vector<Cell> folded_;
  std::vector<char> judged_;
  std::vector<std::pair<double, double>> trace_;
  dsl::SimTime trace_every_;
  dsl::SimTime next_trace_ = 0;
};

}  // namespace crazysim::rt
