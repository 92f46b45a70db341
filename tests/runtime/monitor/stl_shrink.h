// Shrinking a failing (expectation, trace) case of the STL differential test to a small
// one that still fails the same way: a node replaced by one of its children (a quantifier
// by its body with the variable fixed to a drone), windows and dwells shortened, windows
// made absolute, aggregates and drones of a quantified set dropped, the trace cut short.
#pragma once

#include <functional>

#include "dsl/scenario.h"
#include "tests/runtime/monitor/stl_reference.h"

namespace crazysim::rt::stl_ref {

struct ShrinkCase {
  dsl::Expectation expectation;
  Trace trace;
};

// Greedy: takes the first simpler candidate that `still_fails`, until none does or
// `budget` calls of `still_fails` are spent.
ShrinkCase shrink(ShrinkCase start, const std::function<bool(const ShrinkCase&)>& still_fails,
                  int budget);

// The formula's node count (anchors included).
int node_count(const dsl::Formula& f);

}  // namespace crazysim::rt::stl_ref
