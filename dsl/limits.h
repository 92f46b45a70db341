// Guards against runaway scenario files: exceeding one is a diagnostic, never a hang.
#pragma once

#include <cstddef>

namespace crazysim::dsl {

struct Limits {
  int max_drones = 500;
  int max_loop_iterations = 10000;  // per `for`
  long max_eval_steps = 1000000;    // per file, summed over its variants
  int max_variants = 1000;
  int max_import_depth = 8;
  // Recursion of the evaluator into nested subexpressions and subformulas. The parser's
  // nesting limit (kMaxNesting) keeps every accepted file well under it; chains
  // (`1 + 1 + ...`) are folded in a loop and do not count.
  int max_eval_depth = 500;
};

// What one load took, measured against the limits above: tests and fuzzing bound the front
// end by these counts, never by a clock.
struct Work {
  std::size_t bytes = 0;   // read, over the file and its imports
  std::size_t tokens = 0;  // lexed, the same
  long eval_steps = 0;     // counted against max_eval_steps
  int eval_depth = 0;      // the deepest recursion, against max_eval_depth
};

}  // namespace crazysim::dsl
