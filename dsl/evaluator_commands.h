// Commands at a time (`at 2 s: cf1.go_to(...)`): what the ground station tells the
// drones, as cflib would. Each command has a builder in one table (evaluator_commands.cpp);
// adding a command is adding a row and its builder.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/ast.h"
#include "dsl/call_args.h"
#include "dsl/evaluator_expr.h"
#include "dsl/evaluator_state.h"

namespace crazysim::dsl {

class CommandEvaluator {
 public:
  CommandEvaluator(Diagnostics& diag, Scopes& scopes, VariantState& state, BlockTarget& block,
                   ExprEvaluator& expr)
      : diag_(diag), scopes_(scopes), state_(state), block_(block), ex_(expr) {}

  // A command statement inside `at`: checked, and added to the timeline when its target is.
  void exec_command(const ast::Stmt& s);

  // The commands a timeline knows (`takeoff`, `land`, ...), in the table's order.
  static const std::vector<std::string>& names();

 private:
  // What a builder reads and fills: the statement, the command's name and named
  // arguments, and the command (time, targets, broadcast already set).
  struct Site {
    const ast::Stmt& s;
    const std::string& name;
    CallArgs& args;
    Command& cmd;
  };
  // Builds `site.cmd.body`; false after reporting why it cannot (the command is dropped).
  using Builder = bool (CommandEvaluator::*)(Site& site);
  struct Entry {
    const char* name;
    Builder build;
  };
  static const std::vector<Entry>& table();

  bool build_set(Site& site);
  bool build_takeoff(Site& site);
  bool build_land(Site& site);
  bool build_takeoff_or_land(Site& site, bool takeoff);
  bool build_go_to(Site& site);
  bool build_stop(Site& site);
  bool build_hover(Site& site);
  bool build_velocity(Site& site);
  bool build_follow(Site& site);
  bool build_motor_fault(Site& site);
  bool build_kill(Site& site);
  bool build_battery(Site& site);
  bool build_radio_outage(Site& site);

  // Arguments several commands share.
  std::optional<double> positive_time(Site& site, const char* key, double fallback);
  std::optional<SimTime> until(Site& site, bool required);
  std::optional<double> rate(Site& site, double fallback);
  bool no_broadcast(Site& site);
  bool follow_trajectory(CallArgs& args, Follow& f);

  void error(SourceRange where, const std::string& message, const std::string& help = "") {
    diag_.error(where, message, help);
  }

  Diagnostics& diag_;
  Scopes& scopes_;
  VariantState& state_;
  BlockTarget& block_;
  ExprEvaluator& ex_;
};

}  // namespace crazysim::dsl
