// The tests' reference evaluator of expectations: docs/verification.md ("What a verdict
// means") transcribed as directly as possible, over a whole recorded trace at once. It is
// deliberately naive (every window is scanned tick by tick, every quantifier drone by drone)
// and shares no code with runtime/monitor, so that the differential test
// (stl_differential_test.cpp) can hold the monitor's optimised evaluation to the text.
// The only shortcut is a cache of node values per (node, drone assignment, polarity, tick):
// it changes no result, it only keeps nested windows from costing ticks^depth.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/monitor/observation.h"

namespace crazysim::rt::stl_ref {

// [tick][drone]; tick k is at t = k ms, the last tick is the run's end.
using Trace = std::vector<std::vector<DroneObservation>>;

constexpr dsl::SimTime kTickUs = 1000;

// A robustness (r, s) with where it was attained (the tick and up to two drones, -1 when
// missing) and where it came from.
struct RefValue {
  double r = 0;
  bool zero_holds = true;  // s: + (true) or - (false)
  long tick = -1;          // -1: no instant (an empty window's default)
  int a = -1, b = -1;
  bool no_value = false;  // the pessimistic value of a signal without a value
  bool vacuous = false;   // the default of an empty window (no signal decided it)
};

bool holds(const RefValue& v);
// The value order: by r, then s (- below +).
bool value_less(const RefValue& x, const RefValue& y);
bool value_equal(const RefValue& x, const RefValue& y);
// The provenance order (t, a, b), a missing one counting as -1.
bool provenance_less(const RefValue& x, const RefValue& y);
// min / max with the smallest-provenance tie rule.
RefValue min_value(const RefValue& x, const RefValue& y);
RefValue max_value(const RefValue& x, const RefValue& y);
RefValue negate(RefValue v);

struct RefResult {
  double robustness = 0;
  bool zero_holds = true;
  bool holds = true;             // the formula's value holds (before `fails`)
  bool passes = true;            // the verdict is pass (or xfail for a `fails` expectation)
  std::optional<double> margin;  // r when the units agree and r is finite
  std::optional<double> worst_time_s;
  std::vector<std::string> worst_drones;
  bool no_value = false;
  bool vacuous = false;
};

// Where docs/verification.md ("What a verdict means") leaves a choice open, the reference takes the
// most literal reading by default; these switch to the other reading (the lead decides which one
// the text should say; see the differential test's CRAZYSIM_STL_READING).
struct ReferenceReadings {
  // An empty window's default (+-inf) is attained at no instant, which counts as t = -1
  // in ties (as a missing drone does); true: at the tick judged, t_k.
  bool empty_window_at_judged_tick = true;  // the semantics (docs/verification.md)
  // An aggregate without a sample with a value: the no-value atom at the tick judged, t_k;
  // true: at its window's first tick.
  bool empty_aggregate_at_window_start = false;
  // An anchor's atoms take the no-value rule by the negations around the anchored
  // operator and inside the anchor; true: the anchor is judged on its own (even).
  bool anchor_judged_on_its_own = true;  // the semantics
  // The margin needs every comparison of the formula, anchors included, in one unit and no
  // true/false atom but inside/outside; true: anchors are left out.
  bool margin_without_anchors = true;  // the semantics
  // `fails`: xfail when the formula does not hold; true: not when it failed only for want of
  // a value (then fail), as the monitor does since "monitor tests in the language".
  bool xfail_needs_a_value = true;  // the semantics
};

class ReferenceEvaluator {
 public:
  // All arguments must outlive the evaluator.
  ReferenceEvaluator(const dsl::Expectation& expectation, const Trace& trace,
                     const std::vector<std::string>& drone_names, const ObservedVariables& observed,
                     ReferenceReadings readings = {});

  RefResult evaluate();

  // rho(formula, k, assignment) with the polarity (+1, or -1 under an odd number of
  // negations) that decides the no-value rule. `assignment[v]`: the drone variable v is
  // bound to, -1 when unbound.
  RefValue rho(const dsl::Formula& f, long k, const std::vector<int>& assignment, int polarity);

  // The value of signal `s` at tick k for the assignment (NaN = no value) and the drones
  // that attain it (a, b; -1 when missing).
  double signal_value(const dsl::Signal& s, long k, const std::vector<int>& assignment, int& a,
                      int& b) const;

  long last_tick() const { return static_cast<long>(trace_.size()) - 1; }

 private:
  RefValue rho_uncached(const dsl::Formula& f, long k, const std::vector<int>& assignment,
                        int polarity);
  RefValue atom(const dsl::Formula& f, long k, const std::vector<int>& assignment, int polarity);
  RefValue aggregate_atom(const dsl::Formula& f, long k, const std::vector<int>& assignment,
                          int polarity);
  // The ticks lo..hi of the window of `f` judged at k; lo > hi when empty.
  std::pair<long, long> window_ticks(const dsl::Formula& f, long k,
                                     const std::vector<int>& assignment, int polarity);
  int drone_of(const dsl::DroneTerm& term, const std::vector<int>& assignment) const;

  ReferenceReadings readings_;
  const dsl::Expectation& expectation_;
  const Trace& trace_;
  const std::vector<std::string>& names_;
  const ObservedVariables& observed_;
  using Key = std::tuple<const dsl::Formula*, std::vector<int>, int>;
  std::map<Key, std::vector<std::optional<RefValue>>> cache_;
};

// The unit a comparison of this signal kind is written in ("m", "m/s", ...).
std::string unit_of(dsl::SignalKind kind);

}  // namespace crazysim::rt::stl_ref
