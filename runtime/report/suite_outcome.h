// What a set of runs adds up to: counts per verdict, the statistical expectations over
// seed sweeps (runtime/report/seed_statistics.h), and the exit code of the command
// (2 when any run has errors, else 1 when any run or statistical expectation fails, else 5
// when any run judged nothing and empty runs are not allowed, else 0).
#pragma once

#include <string>
#include <vector>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

struct SuiteOutcome {
  int pass = 0, fail = 0, error = 0;    // runs (an all-xfail run counts as pass)
  int empty = 0;                        // runs that judged nothing (Verdict::Empty)
  std::vector<std::string> empty_runs;  // their labels (run_label), in the order given
  int stat_pass = 0, stat_fail = 0;     // statistical expectations (xfail counts as pass)
  bool allow_empty = false;             // --allow-empty: empty runs do not make it exit 5
  // An error outside the runs, already printed: an input that names no scenario (an empty
  // folder, a glob matching nothing), an unknown --variant, a report that was not written.
  bool other_error = false;
  // A signal stopped the suite (the command exits 128 + its number, see check_command.cpp).
  std::string interrupted_by;  // "SIGINT", "SIGTERM"; "" when it ran to the end
  int not_flown = 0;           // runs it did not fly
  // A shard a CI engine's variables chose: "shard 2/4 from GitLab (CI_NODE_INDEX=2 ...)".
  std::string shard_note;
  // pytest's code for "no tests ran": a suite that judged nothing somewhere is not a pass.
  static constexpr int kExitEmpty = 5;
  int exit_code() const {
    if (error || other_error) return 2;
    if (fail || stat_fail) return 1;
    return empty > 0 && !allow_empty ? kExitEmpty : 0;
  }
};

SuiteOutcome suite_outcome(const std::vector<RunResult>& runs);

// "12 runs: 10 pass, 1 fail, 1 error" (", 2 empty" when some judged nothing), then
// "; 2 over seeds: 1 pass, 1 fail" when there are statistical expectations.
std::string outcome_line(const SuiteOutcome& o);

// Writes `text` to `path`, replacing it; false with a message in `error` on failure.
bool write_text_file(const std::string& path, const std::string& text, std::string* error);

// Reads a whole file; false with a message in `error` on failure.
bool read_text_file(const std::string& path, std::string* text, std::string* error);

}  // namespace crazysim::rt::report
