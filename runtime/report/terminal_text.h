// The verdicts as a terminal shows them (`crazysim check`, `run` and `serve`): one line
// per run with its verdict and time, and under a failed run (or every run with -v) each
// expectation with its line, margin, worst time and drones. Colour only when asked (the
// caller decides from NO_COLOR and isatty).
#pragma once

#include <string>
#include <vector>

#include "runtime/report/seed_statistics.h"
#include "runtime/report/suite_outcome.h"
#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

struct TerminalStyle {
  bool color = false;
  bool verbose = false;  // expectations of every run, not only of failed ones
};

// "scenarios/a.scn [latency=20ms]: PASS (4 expectations, 12.0 s simulated in 0.81 s, 14.8x real
// time)"
std::string run_line(const RunResult& r, const TerminalStyle& style);

// The expectation lines shown under a run (empty for a passing run unless verbose):
// "  scenarios/a.scn:12: fail  separation(cf) >= 0.3 m  margin -0.042 m at 4.200 s (cf1, cf2)"
// then its notable events (crashes, collisions, numerical trouble), at most a few.
std::string detail_lines(const RunResult& r, const TerminalStyle& style);

// The statistical expectations judged over seed sweeps, after the runs:
// "scenarios/g.scn:9: FAIL over seeds  gusty: altitude(cf1) <= 1.02 m in 95 % of seeds"
// "  14 of 20 seeds satisfy it (19 needed, in 95 % of seeds); worst margin ... (seed 7), ..."
// "  failing seeds: 2 (margin -0.003 m), 7 (margin -0.012 m), ..." (every seed with -v).
std::string statistics_lines(const std::vector<SeedStatistic>& stats, const TerminalStyle& style);

// The times a suite's summary shows: simulated, elapsed on the wall clock (what the CI job
// waited) and the sum of the runs' wall times (more than elapsed when runs fly in parallel).
struct SuiteTimes {
  double sim_s = 0;
  double elapsed_s = 0;
  double runs_s = 0;
};

// The closing summary: "12 runs: 11 pass, 1 fail, 0 error; 96.0 s simulated in 4.2 s
// (8.1 s of runs) -> FAIL". With statistical expectations: "...; 2 over seeds: 1 pass,
// 1 fail; ..." (and they count in the overall verdict). The overall word follows the exit
// code: ERROR (2), FAIL (1), EMPTY (5), PASS (0); INCOMPLETE when a signal stopped the suite
// ("...; 3 not flown (stopped by SIGINT); ...").
std::string summary_line(const SuiteOutcome& o, const SuiteTimes& times,
                         const TerminalStyle& style);

// Before the summary, when runs judged nothing: "2 runs judged nothing (no expectation, or
// none judged): a.scn, b.scn [x=1]" and what it means for the exit code; "" otherwise.
std::string empty_runs_line(const SuiteOutcome& o, const TerminalStyle& style);

}  // namespace crazysim::rt::report
