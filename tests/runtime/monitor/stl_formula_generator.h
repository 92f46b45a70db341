// Random well-typed, closed STL expectations for the differential test: every signal, every
// comparison, connective, temporal operator (absolute, relative and anchored windows),
// aggregate and quantifier, nested up to a depth. Thresholds are drawn near the trace's own
// values (sometimes exactly one of them) so that verdicts go both ways and ties happen.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "tests/runtime/monitor/stl_reference.h"

namespace crazysim::rt::stl_ref {

// Ways to steer clear of a known class of disagreement while it is being fixed, so that
// the test can look for others (CRAZYSIM_STL_AVOID in stl_differential_test.cpp).
struct GeneratorOptions {
  // Absolute windows start at or before the last tick.
  bool avoid_absolute_windows_past_end = false;
  // Anchored windows only where the anchor is under an even number of negations.
  bool avoid_anchors_under_negation = false;
};

class FormulaGenerator {
 public:
  // `trace` and `observed` must outlive the generator.
  FormulaGenerator(const Trace& trace, const ObservedVariables& observed, std::uint64_t seed,
                   GeneratorOptions options = {});

  dsl::Expectation generate(int max_depth = 4);

 private:
  dsl::FormulaPtr formula(int depth, bool aggregate_allowed, const dsl::Window& aggregate_window);
  dsl::FormulaPtr atom(bool aggregate_allowed, const dsl::Window& aggregate_window);
  dsl::FormulaPtr anchor_event();
  dsl::Window window(bool allow_relative, bool allow_anchored);
  dsl::SimTime time_us();  // a time in or near the trace, sometimes off the ms grid
  dsl::DroneTerm drone_term();
  dsl::DroneSet drone_subset(bool allow_single);
  double threshold_near(const dsl::Signal& s);
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  GeneratorOptions options_;
  const Trace& trace_;
  const ObservedVariables& observed_;
  std::mt19937_64 rng_;
  int drones_;
  long last_tick_;
  dsl::Expectation current_;        // the variables of the expectation being built
  std::vector<int> scope_;          // the variables bound around the node being built
  int polarity_ = +1;               // -1 under an odd number of negations
  std::vector<std::string> names_;  // placeholder names for the signal sampler
};

}  // namespace crazysim::rt::stl_ref
