// Verdicts as the reports spell them, both ways.
#pragma once

#include <optional>
#include <string>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

// "pass", "fail", "xfail", "error", "empty" (a run that judged nothing).
const char* verdict_text(Verdict v);

// The verdict spelled `text`, or none.
std::optional<Verdict> parse_verdict(const std::string& text);

}  // namespace crazysim::rt::report
