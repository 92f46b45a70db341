// What `crazysim check` prints: one line per run with its verdict and time, and under a
// failed run (or every run with -v) each expectation with its line, margin, worst time
// and drones; a progress bar (simulated time, real-time factor) for TTYs. Colour only
// when asked (the caller decides from NO_COLOR and isatty).
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

#include "runtime/report/seed_statistics.h"
#include "runtime/report/suite_outcome.h"
#include "runtime/sim/run_result.h"

namespace crazysim::cli {

struct TerminalStyle {
  bool color = false;
  bool verbose = false;  // expectations of every run, not only of failed ones
};

// "scenarios/a.scn [latency=20ms]: PASS (4 expectations, 12.0 s simulated in 0.81 s, 14.8x real
// time)"
std::string run_line(const rt::RunResult& r, const TerminalStyle& style);

// The expectation lines shown under a run (empty for a passing run unless verbose):
// "  scenarios/a.scn:12: fail  separation(cf) >= 0.3 m  margin -0.042 m at 4.200 s (cf1, cf2)"
// then its notable events (crashes, collisions, numerical trouble), at most a few.
std::string detail_lines(const rt::RunResult& r, const TerminalStyle& style);

// The statistical expectations judged over seed sweeps, after the runs:
// "scenarios/g.scn:9: FAIL over seeds  gusty: altitude(cf1) <= 1.02 m in 95 % of seeds"
// "  14 of 20 seeds satisfy it (19 needed, in 95 % of seeds); worst margin ... (seed 7), ..."
// "  failing seeds: 2 (margin -0.003 m), 7 (margin -0.012 m), ..." (every seed with -v).
std::string statistics_lines(const std::vector<rt::report::SeedStatistic>& stats,
                             const TerminalStyle& style);

// The closing summary: "12 runs: 11 pass, 1 fail, 0 error; 96.0 s simulated in 8.1 s".
std::string summary_line(int pass, int fail, int error, double sim_s, double wall_s,
                         const TerminalStyle& style);
// With statistical expectations: "...; 2 over seeds: 1 pass, 1 fail; ..." (and they count
// in the overall verdict).
std::string summary_line(const rt::report::SuiteOutcome& o, double sim_s, double wall_s,
                         const TerminalStyle& style);

// A one-line progress bar redrawn in place on a terminal (thread-safe).
class ProgressBar {
 public:
  ProgressBar(std::FILE* out, int runs, double total_sim_s);
  // Adds simulated seconds flown (by any run).
  void advance(double sim_s);
  void run_done();
  // Erases the bar so that a normal line can be printed; the next update redraws it.
  void clear();

 private:
  void draw_locked();
  std::FILE* out_;
  int runs_, done_ = 0;
  double total_sim_s_, sim_s_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
  std::mutex mutex_;
};

}  // namespace crazysim::cli
