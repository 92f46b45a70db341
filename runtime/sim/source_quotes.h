// Diagnostics found after loading (the runtime's: unknown params, unsupported commands)
// carry no source text; this quotes their lines from the scenario file, so that they
// print with a caret like the front end's.
#pragma once

#include <string>
#include <vector>

#include "dsl/diagnostic.h"

namespace crazysim::rt {

// Fills `source_line` of every located diagnostic that lacks it, when `file` can be read.
void quote_source_lines(const std::string& file, std::vector<dsl::Diagnostic>& diagnostics);

}  // namespace crazysim::rt
