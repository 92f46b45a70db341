// Expectations: formulas of signal temporal logic over the run's signals, with time
// windows and quantifiers over drones (dsl/scenario.h; docs/verification.md says what they
// mean).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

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
  // After the whole file: windows anchored at a command or fault (`after cf1.land`) get
  // that command's time, from the finished timeline.
  void finish();

 private:
  // What a formula sees where it is written.
  struct Context {
    std::vector<std::pair<DroneSet, int>> bound;  // sets bound by quantifiers, innermost last
    // The window an aggregate here is taken over, when it is absolute.
    std::optional<Window> aggregate_window;
    std::string aggregate_blocker;  // why an aggregate is not allowed here ("" = it is)
    bool in_event = false;          // inside `after E`: no temporal operators
  };
  // An implicit drone variable: a set no quantifier binds.
  struct Implicit {
    DroneSet set;
    Quantifier quantifier;
    int variable;
  };
  // A window anchored at the first command or fault of a kind on some drones.
  struct PendingAnchor {
    Formula* node;
    DroneSet drones;
    std::string command;  // a command's name; "fault" is any fault
    SimTime from, to;
    bool to_end;
    SourceRange where;
    const SourceFile* file;
    std::size_t expectation;
  };

  void error(SourceRange where, const std::string& message, const std::string& help = "") {
    diag_.error(where, message, help);
  }
  std::shared_ptr<Formula> formula(const ast::Expr& e, Context& ctx);
  std::shared_ptr<Formula> formula_leaf(const ast::Expr& e, Context& ctx);  // not and, or
  std::shared_ptr<Formula> group(const ast::Expr& g, Context& ctx, bool top);
  std::shared_ptr<Formula> quantified(const ast::Expr& e, Context& ctx);
  std::shared_ptr<Formula> comparison(const ast::Expr& e, Context& ctx);
  std::shared_ptr<Formula> truth_signal(const ast::Expr& e, Context& ctx);
  std::optional<Signal> signal(const ast::Expr& e, Aggregate* aggregate, Context& ctx);
  // A drone argument: one drone, a bound set, or a new implicit variable.
  std::optional<DroneTerm> drone_term(const Value& v, Quantifier implicit, Context& ctx,
                                      const std::string& what);
  // The window of a clause into `op` (an event's command: into pending_here_).
  bool window(const ast::WindowSyntax& w, Context& ctx, Formula& op);
  std::optional<DroneSet> sorted_set(const Value& v, const std::string& what);

  Diagnostics& diag_;
  VariantState& state_;
  ExprEvaluator& ex_;
  const SourceFile* main_;
  // The expectation being evaluated.
  std::vector<DroneVariable>* variables_ = nullptr;
  std::vector<Implicit> implicit_;
  std::vector<PendingAnchor> pending_here_;  // of the current expectation
  std::vector<PendingAnchor> pending_;       // of the expectations kept
};

}  // namespace crazysim::dsl
