// What a set of runs adds up to: counts per verdict, the statistical expectations over
// seed sweeps (runtime/report/seed_statistics.h), and the exit code of the command
// (2 when any run has errors, else 1 when any run or statistical expectation fails, else 0).
#pragma once

#include <string>
#include <vector>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

struct SuiteOutcome {
  int pass = 0, fail = 0, error = 0;  // runs (an all-xfail run counts as pass)
  int stat_pass = 0, stat_fail = 0;   // statistical expectations (xfail counts as pass)
  // An error outside the runs, already printed: an input that names no scenario (an empty
  // folder, a glob matching nothing), an unknown --variant, a report that was not written.
  bool other_error = false;
  int exit_code() const { return (error || other_error) ? 2 : (fail || stat_fail) ? 1 : 0; }
};

SuiteOutcome suite_outcome(const std::vector<RunResult>& runs);

// "12 runs: 10 pass, 1 fail, 1 error", then "; 2 over seeds: 1 pass, 1 fail" when there are
// statistical expectations.
std::string outcome_line(const SuiteOutcome& o);

// Writes `text` to `path`, replacing it; false with a message in `error` on failure.
bool write_text_file(const std::string& path, const std::string& text, std::string* error);

// Reads a whole file; false with a message in `error` on failure.
bool read_text_file(const std::string& path, std::string* text, std::string* error);

}  // namespace crazysim::rt::report
