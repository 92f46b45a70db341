// What one expectation came to: its verdict, margin and worst point, as the monitor
// judged it (runtime/monitor/expectation_monitor.h) and the reports print it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crazysim::rt {

// Empty is a run's verdict only: nothing was judged (no expectation, or every one vacuous),
// which is not a pass (`check` exits 5 for it, as pytest does for no tests).
enum class Verdict { Pass, Fail, XFail, Error, Empty };
const char* verdict_name(Verdict v);  // "pass", "fail", "xfail", "error", "empty"

struct ExpectationResult {
  std::string name;
  int line = 0;
  std::string text;
  // Pass, Fail or XFail; Error: not judged (the formula cannot be monitored, or the run had
  // errors: then no margin, time or drone is given, and `note` says why).
  Verdict verdict = Verdict::Pass;
  std::optional<double> margin;  // in `unit`; none when not a single comparison
  // The formula's robustness at time 0 (docs/verification.md, "What a verdict means"): r
  // (+-inf possible) and whether r = 0 holds; `margin` is r when it has a unit and is finite.
  double robustness = 0;
  bool zero_holds = true;
  // The robustness came from a signal with no value (then `note` says which).
  bool no_value = false;
  // Nothing was judged: every window the formula looked in was empty (the value is +-inf
  // without any signal deciding it), e.g. `after crashed(cf3)` when cf3 never crashed.
  bool vacuous = false;
  std::string unit;
  std::optional<double> worst_time_s;  // when the margin was smallest
  std::vector<std::string> worst_drones;
  // Why the verdict is what it is where the margin cannot say (e.g. never judged).
  std::string note;
  // `in P % of seeds` (P/100): judged over the seeds of its sweep (report/seed_statistics.h);
  // `verdict` is this seed's outcome and does not make the run fail.
  std::optional<double> seed_share;
  bool must_fail = false;  // `... fails`: xfail when it fails
  // Margin over time, decimated, for plots: (t s, margin).
  std::vector<std::pair<double, double>> margin_trace;
};

// A run with errors judges nothing (docs/verification.md, "What a verdict means"): what
// its monitors saw of a flight that did not happen, or did not finish, is no verdict.
// Makes `e` an error with no margin, time, drones or trace, and `reason` as its note.
void withdraw_verdict(ExpectationResult& e, const std::string& reason);

}  // namespace crazysim::rt
