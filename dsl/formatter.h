// `crazysim fmt`: the one canonical layout of a scenario file (docs/scenario-language.md,
// "Layout"). The formatter only changes the spaces between tokens, the indentation and the
// comments' spacing: it never moves a token to another line (unnamed expectations are named
// after their line), never adds, drops or reorders a token, and keeps every comment.
#pragma once

#include <optional>
#include <string>

#include "dsl/reporter.h"
#include "dsl/source_file.h"

namespace crazysim::dsl {

// The formatted text of `file`, or nullopt when it does not lex or parse (the diagnostics
// are in `reporter`). The result is checked before it is returned: it lexes to the same
// tokens, on the same lines, with the same comments (else nullopt and an error).
std::optional<std::string> format_scenario(const SourceFile& file, Reporter& reporter);

}  // namespace crazysim::dsl
