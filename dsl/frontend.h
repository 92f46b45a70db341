// The front end of the scenario language: text in, scenarios (one per sweep variant)
// or diagnostics out. Never throws on bad input, never crashes on any bytes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/limits.h"
#include "dsl/scenario.h"

namespace crazysim::dsl {

struct LoadResult {
  std::vector<Scenario> variants;  // empty when there are errors
  std::vector<Diagnostic> diagnostics;
  Work work;        // what the load took (dsl/limits.h)
  bool ok() const;  // no error-severity diagnostic
};

// Parses and evaluates scenario text; `file` names it in diagnostics.
LoadResult load_scenario_text(std::string_view text, const std::string& file);

// The same with other limits on drones, loops, steps and variants (tests, fuzzing).
LoadResult load_scenario_text(std::string_view text, const std::string& file, const Limits& limits);

// Reads and loads a file; an unreadable file is a diagnostic too.
LoadResult load_scenario_file(const std::string& path);

}  // namespace crazysim::dsl
