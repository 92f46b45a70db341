// Sweeps: `sweep latency in [0 ms, 20 ms]` multiplies a scenario into variants, one per
// combination of swept values, each evaluated on its own with the values bound.
#pragma once

#include <string>
#include <vector>

#include "dsl/ast.h"
#include "dsl/evaluator_expr.h"
#include "dsl/evaluator_state.h"

namespace crazysim::dsl {

// Names a variable cannot take: they already mean something.
bool is_reserved_name(const std::string& name);

struct Sweep {
  std::string name;
  std::vector<Value> values;
};

struct SweepPlan {
  std::vector<Sweep> sweeps;  // in source order; the last one varies fastest
  bool seed_swept = false;
  // The file has errors: it runs once, unswept, with `fallback` bound (each swept name to
  // its first value, or to nothing when its values are broken, so that its uses stay quiet).
  bool broken = false;
  std::vector<Scopes::Binding> fallback;
  // How many variants the sweeps make; 0 after reporting that they make too many.
  std::size_t variant_count = 1;
  // The bindings of variant k and its name ("latency=20ms,seed=3").
  std::vector<Scopes::Binding> bindings(std::size_t k, std::string* name) const;
};

// Reads every top-level `sweep` of `file` (and, on trial, the top-level `let`s a sweep
// may read, bound into `scopes`). Errors are reported; when there are any, the plan is
// `broken`: the rest is reported once, unswept.
SweepPlan collect_sweeps(const ast::File& file, Diagnostics& diag, Scopes& scopes,
                         ExprEvaluator& expr);

}  // namespace crazysim::dsl
