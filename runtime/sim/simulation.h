// The lock-step loop: one tick = 1 ms of simulated time, run as named stages
// (radio delivery, ground station, firmware, physics, monitors). Deterministic:
// the same scenario and seed give the same result whatever the thread count.
#pragma once

#include <functional>
#include <memory>

#include "dsl/scenario.h"
#include "runtime/sim/run_result.h"

namespace crazysim::rt {

struct RunOptions {
  int threads = 1;            // worker threads for the fleet's partitions
  double timeout_s = 0;       // wall-time bound; 0 = none (only check mode reads the clock)
  // Called about every 100 ms of simulated time with (sim s, duration s).
  std::function<void(double, double)> progress;
};

// Flies a whole scenario and returns its result.
RunResult run_scenario(const dsl::Scenario& scenario, const RunOptions& options);

}  // namespace crazysim::rt
