// A located message about a scenario file, printed as
//   FILE:LINE:COL: error: message
//     <source line>
//     ^~~~
//   help: ...
#pragma once

#include <string>
#include <vector>

#include "dsl/scenario.h"

namespace crazysim::dsl {

struct Diagnostic {
  enum class Severity { Error, Warning, Note } severity = Severity::Error;
  std::string file;
  SourceRange where;  // line 0 = no location (e.g. unreadable file)
  std::string message;
  std::string help;         // "" = none
  std::string source_line;  // the text of `where.line`, for the caret display
};

// The whole multi-line text of one diagnostic, ending in '\n'.
std::string format_diagnostic(const Diagnostic& d);

}  // namespace crazysim::dsl
