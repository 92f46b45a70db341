// Turns scenario text into tokens. Rejects NUL bytes, invalid UTF-8 outside strings
// and unknown characters with a diagnostic each (one per run of bad bytes).
#pragma once

#include <vector>

#include "dsl/reporter.h"
#include "dsl/source_file.h"
#include "dsl/token.h"

namespace crazysim::dsl {

// The whole file as tokens, ending in Tok::End. Newlines inside ( ) and [ ] are dropped.
std::vector<Token> lex(const SourceFile& file, Reporter& reporter);

}  // namespace crazysim::dsl
