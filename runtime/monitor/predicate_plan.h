// How an expectation's predicate ranges over a fleet, decided once before the run.
//
// A signal whose argument names several drones (a fleet, `all`) stands for one drone of
// that set: the whole predicate is judged per drone, and "for every drone" (or "for some
// drone", `some(cf)`) is taken outermost. `not crashed(cf)` is "for every drone d of cf,
// d did not crash". Every mention of the same set (with the same quantifier) is the same
// drone: `altitude(cf) > 1 m or landed(cf)` is judged drone by drone. Different sets are
// independent drones. `separation(D)` stands for one pair of D the same way.
//
// Robustness keeps this exact without a cross product: every connective is monotone in
// each operand, so a variable may be reduced (min for "every", max for "some"; swapped
// under an odd number of negations) at any node that holds all its mentions. A drone
// variable is kept per drone as far up as it can go: to the root, where each drone's
// value is folded over the window on its own (`eventually landed(cf)`: every drone lands
// at some instant, not necessarily the same one). Where it meets another fleet's variable
// it is reduced at that instant; a pair variable is reduced as low as it can be (the
// closest pair, found in O(N)). A predicate that would need two variables at once in one
// node (`(altitude(a) > 1 m and altitude(b) > 1 m) or (landed(a) and landed(b))` for two
// fleets a and b) is refused.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dsl/scenario.h"

namespace crazysim::rt {

struct PlanVariable {
  enum class Kind { Drones, Pairs } kind = Kind::Drones;
  dsl::DroneSet set;
  dsl::Quantifier quantifier = dsl::Quantifier::Every;
  std::vector<std::pair<int, int>> pairs;  // Pairs: (set[i], set[j]), i < j, when materialized
  int lca = -1;                            // the node where it is reduced
  int mentions = 0;
  int slots() const {
    return kind == Kind::Drones ? static_cast<int>(set.size()) : static_cast<int>(pairs.size());
  }
};

struct PlanNode {
  const dsl::Predicate* p = nullptr;
  std::vector<int> children;
  int polarity = +1;     // -1 under an odd number of negations (not, the left of implies)
  int var = -1;          // leaf: its variable (-1: a single drone or pair, one value)
  int domain = -1;       // the variable its value ranges over before reduction
  bool reduce = false;   // reduce `domain` at this node's output
  int out_domain = -1;   // after reduction
  int accumulator = -1;  // aggregate leaves: index into the monitor's accumulators
};

class PredicatePlan {
 public:
  explicit PredicatePlan(const dsl::Predicate& root);

  // Empty when the predicate can be judged; otherwise why not (for a located error).
  const std::string& problem() const { return problem_; }
  const std::vector<PlanNode>& nodes() const { return nodes_; }  // nodes()[0] is the root
  const std::vector<PlanVariable>& variables() const { return vars_; }
  int aggregates() const { return aggregates_; }
  // The unit all leaves share ("m" for inside/outside, their comparison's unit otherwise);
  // empty when they differ or a leaf is true/false (a ±1 robustness has no unit).
  const std::string& unit() const { return unit_; }

 private:
  int build(const dsl::Predicate& p, int polarity, int parent);
  int variable_of(const dsl::Predicate& p);
  void note_unit(const std::string& unit);
  bool within(int node, int ancestor) const;
  void place_reductions();

  std::vector<PlanNode> nodes_;
  std::vector<int> parent_, depth_;
  std::vector<PlanVariable> vars_;
  std::string problem_;
  std::string unit_;
  bool unit_set_ = false;
  int aggregates_ = 0;
};

}  // namespace crazysim::rt
