// The recursive-descent parser of the scenario language. Reports each syntax error
// once and resumes at the next statement, so one run shows every error of a file.
#pragma once

#include <vector>

#include "dsl/ast.h"
#include "dsl/reporter.h"
#include "dsl/source_file.h"
#include "dsl/token.h"

namespace crazysim::dsl {

// Deepest nesting of expressions and blocks the parser accepts; deeper is an error.
constexpr int kMaxNesting = 100;

// Most operators, calls, indices and members chained in one expression (`a + b + ...`,
// `x.y.z`): each makes the tree one level deeper, so the evaluator's recursion stays bounded.
constexpr int kMaxChain = 1000;

// Parses the tokens of `file` (from lex()); errors go to `reporter`.
ast::File parse(const SourceFile& file, const std::vector<Token>& tokens, Reporter& reporter);

}  // namespace crazysim::dsl
