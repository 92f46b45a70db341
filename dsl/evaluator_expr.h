// Expressions: names, arithmetic with dimensions, vectors, lists, ranges, math
// functions, trajectory values; and the checked conversions every statement uses to
// read a value as what it needs (a duration, a position, a set of drones...).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/ast.h"
#include "dsl/evaluator_state.h"
#include "dsl/value.h"

namespace crazysim::dsl {

class ExprEvaluator {
 public:
  // `main` is the scenario file (a trajectory file named in an import is resolved apart).
  ExprEvaluator(Diagnostics& diag, Scopes& scopes, VariantState& state, const SourceFile* main)
      : diag_(diag), scopes_(scopes), state_(state), main_(main) {}

  Value eval(const ast::Expr& e);

  // Checks that v is a Number of dimension `dim`; reports and returns nullopt otherwise.
  // `what` names it in the message ("a duration", "`height`").
  std::optional<double> quantity(const Value& v, Dim dim, const std::string& what);
  std::optional<Vec3> vector3(const Value& v, Dim dim, const std::string& what);
  std::optional<SimTime> time_value(const Value& v, const std::string& what);
  std::optional<bool> truth(const Value& v, const std::string& what);
  std::optional<std::string> text(const Value& v, const std::string& what);
  std::optional<int> whole_number(const Value& v, const std::string& what);
  std::optional<DroneSet> drones(const Value& v, const std::string& what);
  // The values of a range with a step (`50 ms .. 100 ms step 10 ms`): at most `limit`,
  // else reported; `what` names it ("a swept range").
  std::optional<std::vector<Value>> stepped_values(const Value& range, const std::string& what,
                                                   long limit);
  // The box of a `box(min: .., max: ..)` value, min below max on every axis; reports
  // otherwise, with `example` (a whole line or call) in the hint.
  std::optional<Box> box(const Value& b, const std::string& example);
  // A bare word (`pid`) or a string; reports otherwise.
  std::optional<std::string> word(const ast::Expr& e, const std::string& what);

  // evaluator_trajectories.cpp: trajectory values
  static bool is_trajectory_name(const std::string& f);
  static const std::vector<std::string>& trajectory_names();
  Value make_trajectory(const std::string& f, const std::vector<Value::Field>& fields,
                        SourceRange where);

 private:
  void error(SourceRange where, const std::string& message, const std::string& help = "") {
    diag_.error(where, message, help);
  }
  // Every kind but the chain links, which eval() folds with eval_binary, eval_index and
  // eval_member; each of them turns `acc`, the value of its left operand (items[0]), into
  // its own. Not inlined: a recursion passes through only the frames of its own kinds,
  // and the work after it (combine, pick, apply_unary, call: their locals, their messages)
  // happens in frames of its own, after the recursion returned.
  [[gnu::noinline]] Value eval_leaf(const ast::Expr& e);
  [[gnu::noinline]] Value eval_literal(const ast::Expr& e);
  [[gnu::noinline]] Value eval_paren(const ast::Expr& e);
  [[gnu::noinline]] Value eval_tuple(const ast::Expr& e);
  [[gnu::noinline]] Value eval_list(const ast::Expr& e);
  [[gnu::noinline]] Value eval_range(const ast::Expr& e);
  [[gnu::noinline]] Value range_of(const ast::Expr& e, Value& lo, Value& hi);
  [[gnu::noinline]] Value stepped_range(const ast::Expr& e, Value& range, Value& st);
  [[gnu::noinline]] Value eval_from(const ast::Expr& e);
  [[gnu::noinline]] Value misplaced(const ast::Expr& e);
  [[gnu::noinline]] Value eval_name(const ast::Expr& e);
  [[gnu::noinline]] Value eval_unary(const ast::Expr& e);
  [[gnu::noinline]] Value apply_unary(const ast::Expr& e, Value& x);
  [[gnu::noinline]] Value eval_call(const ast::Expr& e);
  [[gnu::noinline]] Value call(const ast::Expr& e, const std::vector<Value>& args);
  [[gnu::noinline]] void eval_binary(const ast::Expr& e, Value& acc);
  [[gnu::noinline]] Value combine(const ast::Expr& e, Value& a, Value& b);
  [[gnu::noinline]] void eval_index(const ast::Expr& e, Value& acc);
  [[gnu::noinline]] Value pick(const ast::Expr& e, Value& base, Value& index);
  [[gnu::noinline]] void eval_member(const ast::Expr& e, Value& acc);
  [[gnu::noinline]] Value member_of(const ast::Expr& e, const Value& base);
  Value apply_unit(Value v, const ast::Unit& u, SourceRange where);
  std::vector<std::string> known_names() const;

  Diagnostics& diag_;
  Scopes& scopes_;
  VariantState& state_;
  const SourceFile* main_;
};

}  // namespace crazysim::dsl
