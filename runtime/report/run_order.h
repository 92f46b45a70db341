// The order of runs in every report: by file path as given (byte order), then by
// variant in natural order ("latency=20ms" before "latency=100ms"), then by seed.
#pragma once

#include <string>
#include <vector>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

// Natural comparison: runs of digits (with an optional fraction) compare as numbers.
// Returns <0, 0 or >0.
int natural_compare(const std::string& a, const std::string& b);

// True when `a` comes before `b` in a report.
bool run_before(const RunResult& a, const RunResult& b);

// Sorts runs into report order (stable for equal keys).
void sort_runs(std::vector<RunResult>& runs);

// Indices of `runs` in report order, leaving `runs` untouched.
std::vector<std::size_t> report_order(const std::vector<RunResult>& runs);

}  // namespace crazysim::rt::report
