// An expectation's formula compiled for monitoring (docs/verification.md, "What a verdict
// means"). Each node's value depends on an assignment of the drone variables free in it;
// a node is evaluated per assignment of its own variables only, so a quantifier meets the
// cross product of two fleets only where both occur.
//
// Cost: sub-formulas without temporal operators or aggregates ("pointwise") are evaluated
// tick by tick as the run goes; one under `always`/`eventually` with an absolute window is
// folded into a running minimum/maximum there and then (the usual expectation keeps no
// history). Others record their values per tick over the ticks their parents can look at,
// and the temporal operators over them are evaluated at the end with monotone-deque
// sliding minima (linear in the ticks), `until` directly.
#pragma once

#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/monitor/observation.h"
#include "runtime/monitor/robustness.h"
#include "runtime/monitor/signal_values.h"

namespace crazysim::rt {

class FormulaProgram {
 public:
  FormulaProgram(const dsl::Expectation& e, dsl::SimTime run_end,
                 const ObservedVariables& observed);

  const std::string& problem() const { return problem_; }
  void observe(dsl::SimTime t, const std::vector<DroneObservation>& drones);
  // The formula's value at tick 0 over the ticks observed (none observed: vacuous).
  Robustness evaluate() const;
  // The unit every comparison shares ("" for plain numbers: log, param, loss).
  const std::string& unit() const { return unit_; }
  // The value is a margin in that unit: every comparison shares it and no true/false signal
  // but inside/outside is used.
  bool has_margin() const { return has_margin_; }
  // The signal an atom node reads (for notes).
  const dsl::Formula& atom(int node) const { return *nodes_.at(node).f; }
  int ticks_observed() const { return ticks_; }
  // For plots: (t s, value) every few ticks of what the expectation's own clause judges at
  // that instant, over its window, the worst drone's (only when that clause is an `always`
  // or `eventually` over an absolute window of a formula without temporal operators: the
  // usual expectation; empty otherwise). About 500 points.
  const std::vector<std::pair<double, double>>& margin_trace() const { return trace_; }

  static constexpr dsl::SimTime kTick = 1000;  // us: the trace's sample period
  // Assignments of drone variables one node may range over (the cross product of two sets).
  static constexpr int kMaxAssignments = 65536;

 private:
  using K = dsl::Formula::Kind;
  struct Node {
    const dsl::Formula* f = nullptr;
    K kind = K::Compare;
    std::vector<int> kids;  // children (and the anchor, last, for an anchored window)
    int anchor = -1;        // the anchor child's node, if any
    int parent = -1;
    int polarity = 1;
    std::vector<int> vars;  // free drone variables, sorted
    int size = 1;           // assignments: product of the variables' set sizes
    // Per child: the child's assignment for each of ours (Quantified: per slot of its variable).
    std::vector<std::vector<int>> kid_assign;
    bool pointwise = false;  // no temporal operator, aggregate or anchor below
    bool folds = false;      // an absolute always/eventually over a pointwise child: online fold
    bool records = false;    // a pointwise node whose values are kept per tick
    int slot = -1;           // Log/Param: index into DroneObservation::values
    int need_lo = 0, need_hi = 0;  // ticks its parents can look at
  };
  using Signal = std::vector<Robustness>;  // per tick from need_lo (or one value: constant)

  int build(const dsl::Formula& f, int parent, int polarity);
  void plan_needs(int node, long lo, long hi);
  // The drone a term stands for under an assignment of `node`.
  int drone_of(const dsl::DroneTerm& t, int node, int assign) const;
  int slot_of_var(int node, int var, int assign) const;
  Robustness atom_now(int node, int assign, int tick, const std::vector<DroneObservation>& drones);
  Robustness pointwise_now(int node, int assign, int tick);
  Robustness compare_value(const Node& n, double x, int a, int b, int tick) const;
  Robustness no_value(const Node& n, int node, int a, int tick) const;
  // End-of-run evaluation of a node for one assignment over ticks [lo, hi].
  std::vector<Robustness> signal(int node, int assign, int lo, int hi) const;
  Robustness aggregate_value(int node, int assign) const;
  void window_ticks(const dsl::Window& w, int k, int anchor_tick, int& lo, int& hi) const;
  int anchor_tick(int node, int assign) const;

  const dsl::Expectation& e_;
  std::vector<Node> nodes_;
  std::vector<int> order_;  // pointwise nodes, children first
  std::vector<int> var_size_;
  std::string problem_;
  std::string unit_;
  bool unit_set_ = false, unit_mixed_ = false, has_margin_ = false;
  long run_ticks_ = 0;  // ticks the run can have: run_end / kTick
  int ticks_ = 0;       // observed

  // Online state.
  std::vector<std::vector<Robustness>> now_;   // per node, per assignment: this tick's value
  std::vector<std::vector<Robustness>> fold_;  // folding nodes: per assignment
  std::vector<std::vector<char>> folded_any_;
  std::vector<std::vector<Signal>> kept_;  // recording nodes: per assignment, per tick
  // Aggregate atoms: per assignment, the running sums and extremes over their window's
  // ticks so far (in tick order; the first tick of an extreme wins).
  struct Accumulator {
    long count = 0;
    double sum = 0, sum_sq = 0;
    SignalSample max, min;
    int max_tick = -1, min_tick = -1;
  };
  std::vector<std::vector<Accumulator>> acc_;
  std::vector<SetSignal> set_signals_;  // per node
  std::vector<Robustness> scratch_;     // a quantifier's values at this tick
  int trace_node_ = -1;                 // the folding clause the margin trace follows
  int trace_every_ = 1;                 // ticks
  std::vector<std::pair<double, double>> trace_;
};

}  // namespace crazysim::rt
