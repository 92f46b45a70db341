// Expectations: a predicate over signals, a temporal form and a window in time.
#pragma once

#include <optional>

#include "dsl/ast.h"
#include "dsl/evaluator_expr.h"
#include "dsl/evaluator_state.h"

namespace crazysim::dsl {

class ExpectEvaluator {
 public:
  // `main` is the scenario file: expectations of imported files are named after theirs.
  ExpectEvaluator(Diagnostics& diag, VariantState& state, ExprEvaluator& expr,
                  const SourceFile* main)
      : diag_(diag), state_(state), ex_(expr), main_(main) {}

  void exec_expect(const ast::Stmt& s);

 private:
  void error(SourceRange where, const std::string& message, const std::string& help = "") {
    diag_.error(where, message, help);
  }
  PredicatePtr predicate(const ast::Expr& e);
  std::optional<Signal> signal(const ast::Expr& call, Aggregate* aggregate, Dim* dim);

  Diagnostics& diag_;
  VariantState& state_;
  ExprEvaluator& ex_;
  const SourceFile* main_;
  bool aggregate_seen_ = false;  // in the predicate being evaluated
};

}  // namespace crazysim::dsl
