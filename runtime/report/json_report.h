// The machine-readable report (`--json`), schema 1:
//   {"schema": 1, "crazysim": version, "scenarios": [{"file", "title", "variant", "seed",
//    "verdict", "drones", "sim_time_s", "expectations": [...], "events": [...],
//    "diagnostics": [...], "radio": [{"drone", "radio", "uplink": LINK, "downlink": LINK}],
//    "timing": {"wall_s", "rtf"}}],
//    "statistics": [{"file", "group", "name", "line", "text", "share", "verdict", "seeds",
//    "satisfied", "required", "unit", "worst_margin", "worst_seed", "median_margin",
//    "outcomes": [{"seed", "variant", "verdict", "margin"}]}]}
// An expectation is {"name", "line", "text", "verdict", "margin", "unit", "worst_time_s",
// "worst_drones", "must_fail", "seed_share", "vacuous"} ("seed_share" null unless `in P % of
// seeds`; "vacuous" true when nothing was judged). A run's verdict is "pass", "fail",
// "error" or "empty" (nothing judged: no expectation, or every one vacuous).
// "statistics" (runtime/report/seed_statistics.h) derive from the runs: a reader
// recomputes them, so a merged report carries the statistics of all its shards' runs.
// LINK = {"sent", "delivered", "retried", "lost", "latency_histogram_ms": [counts of
// delivered packets, bucket i = [i, i+1) ms]}, one "radio" entry per drone in fleet order.
// Runs in report order (runtime/report/run_order.h); keys in the order above; numbers
// rounded to fixed decimals (times and margins to 1e-6, timing to 1e-3) and non-finite
// values written as null, so that everything but "timing" is the same bytes on every
// machine, and parsing a report and writing it again gives it back unchanged.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/report/suite_manifest.h"
#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

constexpr int kJsonSchema = 1;

// The report text (pretty-printed, ending in a newline); with a manifest, a "suite" object
// {"shard": "K/N", "inputs": [...], "selection" (only when not every run: "-k 'x'")} after
// "crazysim", then "incomplete": false, or true and
// "interrupted": {"signal": "SIGINT", "not_flown": [{"file", "variant", "seed"}]}.
std::string json_report(const std::vector<RunResult>& runs, const SuiteManifest* suite = nullptr);

// What parsing a report gave: the runs (without traces), or an error message.
struct ParsedJsonReport {
  std::vector<RunResult> runs;
  std::string version;                 // "crazysim" field
  std::optional<SuiteManifest> suite;  // none in reports written without one
  std::string error;                   // "" when it parsed
};

// Reads a report written by json_report (for `crazysim merge`). Never throws.
ParsedJsonReport parse_json_report(const std::string& text);

// One file as `check --syntax` judged it: loaded, nothing flown.
struct SyntaxCheck {
  std::string file;
  bool ok = false;   // no error (warnings allowed)
  int variants = 0;  // runs it would fly (0 when it has errors)
  std::vector<dsl::Diagnostic> diagnostics;
};

// The lint report of `check --syntax --json`: {"schema": 1, "crazysim", "mode": "syntax",
// "files": [{"file", "verdict": "ok"|"error", "variants", "diagnostics": [...]}]}, files
// in the order checked, diagnostics as in a run report.
std::string syntax_json_report(const std::vector<SyntaxCheck>& files);

}  // namespace crazysim::rt::report
