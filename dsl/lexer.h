// Turns scenario text into tokens. Rejects NUL bytes, invalid UTF-8 outside strings
// and unknown characters with a diagnostic each (one per run of bad bytes).
#pragma once

#include <vector>

#include "dsl/reporter.h"
#include "dsl/source_file.h"
#include "dsl/token.h"

namespace crazysim::dsl {

// The whole file as tokens, ending in Tok::End. Newlines inside ( ) and [ ] are dropped.
// When `comments` is given, the file's comments are appended to it in order.
std::vector<Token> lex(const SourceFile& file, Reporter& reporter,
                       std::vector<Comment>* comments = nullptr);

}  // namespace crazysim::dsl
