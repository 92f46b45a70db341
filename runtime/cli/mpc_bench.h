// The MPC flying its own model (no firmware, no physics): a closed-loop check that the
// controller converges to its reference, and the solve-time benchmark behind
// `crazysim bench --mpc`. Reads the wall clock only to time solves, which is why it lives
// with the command line rather than in the ground library.
#pragma once

#include <string>
#include <vector>

#include "runtime/ground/mpc/solver.h"
#include "runtime/ground/trajectory.h"

namespace crazysim::rt::mpc {

// What a closed loop on the model measured.
struct ModelLoopResult {
  std::vector<double> solve_us;      // wall time per solve
  std::vector<double> solve_cpu_us;  // this thread's CPU time per solve (no preemption)
  std::vector<double> error_m;       // position error to the reference, per control period
  std::vector<int> evals;            // objective evaluations per solve
  double final_error_m = 0;
  double rms_error_m = 0;  // over the second half of the run
  double max_error_m = 0;  // over the second half of the run
  int failed_solves = 0;   // solutions that were not finite
};

// Flies the model (integrated finely, inputs held for one control period) from x0 along
// `traj` for `seconds` with the MPC at `rate_hz`.
ModelLoopResult fly_on_model(const MpcConfig& config, const Trajectory& traj, const State& x0,
                             double seconds, double rate_hz);

// Summary of a solve-time benchmark.
struct MpcBenchResult {
  int steps = 0;
  double horizon_s = 0;
  int solves = 0;
  double median_us = 0, p99_us = 0, max_us = 0, mean_evals = 0;  // wall time
  double cpu_median_us = 0, cpu_p99_us = 0;  // thread CPU time (a loaded machine preempts)
  double rms_error_m = 0;
};

// Times the paper's case (lemniscate, horizon `horizon_s`, `steps` steps, 100 Hz) for
// `seconds` of simulated flight on the model.
MpcBenchResult bench_mpc(int steps, double horizon_s, double seconds);

// One line per result, for the command line.
std::string format_bench(const MpcBenchResult& r);

}  // namespace crazysim::rt::mpc
