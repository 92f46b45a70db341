// Gives a parsed scenario file its meaning: resolves names, applies and checks units,
// runs let/for/if and turns statements into the scenario model, one per sweep variant.
// The evaluator is split by concern: evaluator_state.h (the state the parts share),
// evaluator_expr.h (expressions), evaluator_world.h, evaluator_drones.h,
// evaluator_commands.h, evaluator_expect.h, evaluator_sweeps.h, and evaluator.cpp (the
// driver, the shared statements and imports).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dsl/ast.h"
#include "dsl/limits.h"
#include "dsl/reporter.h"
#include "dsl/scenario.h"
#include "dsl/source_file.h"
#include "dsl/token.h"

namespace crazysim::dsl {

// One file after lexing and parsing.
struct ParsedFile {
  std::unique_ptr<SourceFile> source;
  std::vector<Token> tokens;
  ast::File syntax;
};

// Finds, reads and parses an imported file (path as written, relative to `from`);
// returns nullptr after reporting when it cannot. The front end provides it.
using ImportLoader = std::function<const ParsedFile*(const std::string& path,
                                                     const SourceFile& from, SourceRange where)>;

// Evaluates `file` into its variants (one when there is no sweep). Errors go to reporter;
// when there are any, the returned scenarios must not be used. `work`, when given, gets
// the steps and the depth the evaluation took.
std::vector<Scenario> evaluate(const ParsedFile& file, Reporter& reporter,
                               const ImportLoader& loader, const Limits& limits = Limits{},
                               Work* work = nullptr);

}  // namespace crazysim::dsl
