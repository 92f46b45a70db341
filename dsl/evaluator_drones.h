// Drones and fleets: where they start, and the settings of their blocks (model,
// controller, estimator, mass, radio profile, positioning, firmware params).
#pragma once

#include <string>

#include "dsl/ast.h"
#include "dsl/evaluator_expr.h"
#include "dsl/evaluator_state.h"
#include "dsl/evaluator_world.h"

namespace crazysim::dsl {

class DroneEvaluator {
 public:
  DroneEvaluator(Diagnostics& diag, Scopes& scopes, VariantState& state, BlockTarget& block,
                 ExprEvaluator& expr, WorldEvaluator& world, BlockRunner& blocks)
      : diag_(diag),
        scopes_(scopes),
        state_(state),
        block_(block),
        ex_(expr),
        world_(world),
        blocks_(blocks) {}

  void exec_drone(const ast::Stmt& s);            // `drone cf1 at (x, y, z) m { ... }`
  void exec_fleet(const ast::Stmt& s);            // `fleet cf = grid(...) { ... }`
  void exec_drone_setting(const ast::Stmt& s);    // in a drone or fleet block
  void exec_battery_setting(const ast::Stmt& s);  // in its `battery { ... }` block

 private:
  void error(SourceRange where, const std::string& message, const std::string& help = "") {
    diag_.error(where, message, help);
  }
  int add_drone(const std::string& name, Vec3 position, SourceRange where);
  // False after reporting that a drone at `p` would start within 0.1 m of one declared.
  bool check_spacing(Vec3 p, SourceRange where, const std::string& what);
  bool check_new_name(const std::string& name, SourceRange where, const char* what);

  Diagnostics& diag_;
  Scopes& scopes_;
  VariantState& state_;
  BlockTarget& block_;
  ExprEvaluator& ex_;
  WorldEvaluator& world_;
  BlockRunner& blocks_;
};

}  // namespace crazysim::dsl
