// The world the drones fly in, the radio profiles between them and the ground station,
// and how they learn their position: the `world`, `radio`, `mocap` and `positioning`
// statements and their settings.
#pragma once

#include <optional>

#include "dsl/ast.h"
#include "dsl/evaluator_expr.h"
#include "dsl/evaluator_state.h"

namespace crazysim::dsl {

class WorldEvaluator {
 public:
  WorldEvaluator(Diagnostics& diag, Scopes& scopes, VariantState& state, BlockTarget& block,
                 ExprEvaluator& expr, BlockRunner& blocks)
      : diag_(diag), scopes_(scopes), state_(state), block_(block), ex_(expr), blocks_(blocks) {}

  void exec_world_setting(const ast::Stmt& s);  // in `world { }`
  void exec_radio(const ast::Stmt& s);          // `radio [name] { }`
  void exec_radio_setting(const ast::Stmt& s, RadioProfile& r);
  // `mocap { }` or `positioning kind`, at top level or in a drone block
  void exec_positioning(const ast::Stmt& s, PositioningSpec& p);
  void exec_mocap_setting(const ast::Stmt& s, PositioningSpec& p);

 private:
  void error(SourceRange where, const std::string& message, const std::string& help = "") {
    diag_.error(where, message, help);
  }
  std::optional<LatencyModel> latency_model(const ast::Expr& e);

  Diagnostics& diag_;
  Scopes& scopes_;
  VariantState& state_;
  BlockTarget& block_;
  ExprEvaluator& ex_;
  BlockRunner& blocks_;
};

}  // namespace crazysim::dsl
