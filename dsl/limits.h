// Guards against runaway scenario files: exceeding one is a diagnostic, never a hang.
#pragma once

namespace crazysim::dsl {

struct Limits {
  int max_drones = 500;
  int max_loop_iterations = 10000;  // per `for`
  long max_eval_steps = 1000000;    // per file, summed over its variants
  int max_variants = 1000;
  int max_import_depth = 8;
};

}  // namespace crazysim::dsl
