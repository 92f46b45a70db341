// Gives a parsed scenario file its meaning: resolves names, applies and checks units,
// runs let/for/if and turns statements into the scenario model, one per sweep variant.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dsl/ast.h"
#include "dsl/limits.h"
#include "dsl/reporter.h"
#include "dsl/scenario.h"
#include "dsl/source_file.h"
#include "dsl/token.h"
#include "dsl/value.h"

namespace crazysim::dsl {
class CallArgs;
}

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
// when there are any, the returned scenarios must not be used.
std::vector<Scenario> evaluate(const ParsedFile& file, Reporter& reporter,
                               const ImportLoader& loader, const Limits& limits = Limits{});

// What a block's statements configure; settings are looked up per context.
enum class Context { Top, World, Radio, Mocap, Drone, Fleet, At, Import };

class Evaluator {
 public:
  Evaluator(const ParsedFile& file, Reporter& reporter, const ImportLoader& loader,
            const Limits& limits);
  std::vector<Scenario> run();

  // ---- used by the statement, expression, command and expectation parts ----
  void error(SourceRange where, const std::string& message, const std::string& help = "");

 private:
  struct Binding {
    std::string name;
    Value value;
  };
  // The names bound in one block, in order, with an index so that a file of many `let`s
  // is not quadratic to evaluate.
  struct Scope {
    std::vector<Binding> items;
    std::unordered_map<std::string, std::size_t> last;  // name -> its latest item
    void push_back(Binding b) {
      last[b.name] = items.size();
      items.push_back(std::move(b));
    }
    const Binding* find(const std::string& name) const {
      auto it = last.find(name);
      return it == last.end() ? nullptr : &items[it->second];
    }
    std::vector<Binding>::const_iterator begin() const { return items.begin(); }
    std::vector<Binding>::const_iterator end() const { return items.end(); }
  };

  // Drone-block target: the drones a `drone`/`fleet` block configures.
  struct Target {
    std::vector<int> drones;
  };

  // evaluator.cpp: the driver and the statements
  Scenario run_variant(const std::vector<Binding>& bindings, const std::string& variant);
  void exec_block(const ast::Block& block, Context ctx);
  void exec(const ast::Stmt& s, Context ctx);
  void exec_setting(const ast::Stmt& s, Context ctx);
  void exec_top_setting(const ast::Stmt& s);
  void exec_let(const ast::Stmt& s);
  void exec_for(const ast::Stmt& s, Context ctx);
  void exec_if(const ast::Stmt& s, Context ctx);
  void exec_at(const ast::Stmt& s, Context ctx);
  void exec_import(const ast::Stmt& s, Context ctx);
  void finish_checks();
  bool step(SourceRange where);  // counts an evaluation step; false once over the limit

  // evaluator_world.cpp: world, radio and positioning blocks
  void exec_world_setting(const ast::Stmt& s);
  void exec_radio(const ast::Stmt& s);
  void exec_radio_setting(const ast::Stmt& s, RadioProfile& r);
  std::optional<LatencyModel> latency_model(const ast::Expr& e);
  void exec_positioning(const ast::Stmt& s, PositioningSpec& p);
  void exec_mocap_setting(const ast::Stmt& s, PositioningSpec& p);

  // evaluator_drones.cpp: drones, fleets and their settings
  void exec_drone(const ast::Stmt& s);
  void exec_fleet(const ast::Stmt& s);
  void exec_drone_setting(const ast::Stmt& s);
  int add_drone(const std::string& name, Vec3 position, SourceRange where);
  bool check_new_name(const std::string& name, SourceRange where, const char* what);

  // evaluator_commands.cpp: commands in `at`
  void exec_command(const ast::Stmt& s);

  // evaluator_trajectories.cpp: trajectory values and `follow`
 public:
  static bool is_trajectory_name(const std::string& f);
  Value make_trajectory(const std::string& f, const std::vector<Value::Field>& fields,
                        SourceRange where);

 private:
  bool build_follow(CallArgs& args, Follow& f, SimTime now);
  std::vector<std::shared_ptr<TrajectorySpec>> trajectory_ids_;  // index = Scenario::trajectories

  // evaluator_expect.cpp: expectations
  void exec_expect(const ast::Stmt& s);
  PredicatePtr predicate(const ast::Expr& e);
  std::optional<Signal> signal(const ast::Expr& call, Aggregate* aggregate, Dim* dim);

  // evaluator_expr.cpp: expressions
 public:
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
  // A bare word (`pid`) or a string; reports otherwise.
  std::optional<std::string> word(const ast::Expr& e, const std::string& what);
  std::string format_quantity(double si, Dim dim) const;
  const Scenario& scenario() const { return *scenario_; }
  Scenario& scenario_mut() { return *scenario_; }
  const SourceFile& file() const { return *file_; }

 private:
  Value eval_name(const ast::Expr& e);
  Value eval_unary(const ast::Expr& e);
  Value eval_binary(const ast::Expr& e);
  Value eval_call(const ast::Expr& e);
  Value eval_index(const ast::Expr& e);
  Value eval_member(const ast::Expr& e);
  Value apply_unit(Value v, const ast::Unit& u, SourceRange where);
  const Value* lookup(const std::string& name) const;
  std::vector<std::string> known_names() const;
  void bind(const std::string& name, Value v, SourceRange where);

  const ParsedFile& main_;
  Reporter& reporter_;
  const ImportLoader& loader_;
  Limits limits_;
  const SourceFile* file_ = nullptr;  // the file of the statement being evaluated
  Scenario* scenario_ = nullptr;
  std::vector<Scope> scopes_;
  std::optional<SimTime> now_;     // inside `at`
  std::vector<int> block_drones_;  // inside a drone or fleet block
  RadioProfile* block_radio_ = nullptr;
  PositioningSpec* block_positioning_ = nullptr;
  long steps_ = 0;
  bool out_of_steps_ = false;
  int import_depth_ = 0;
  std::vector<std::string> import_stack_;
  bool seed_swept_ = false;
  bool saw_seed_share_ = false;
  SourceRange seed_share_where_;
  const SourceFile* seed_share_file_ = nullptr;
  std::map<std::string, int> expectation_lines_;  // default names already used
  std::map<std::string, SourceRange> drone_names_;
  struct TimeCheck {
    SimTime time;
    SourceRange where;
    const SourceFile* file;
    std::string what;
  };
  std::vector<TimeCheck> time_checks_;
  struct AllUse {  // `all` means the drones declared so far: later ones would be missed
    std::size_t drones;
    SourceRange where;
    const SourceFile* file;
  };
  std::vector<AllUse> all_uses_;
  struct SeenSetting {
    std::string key;
    const void* owner;
    SourceRange where;
  };
  std::vector<SeenSetting> seen_settings_;
  bool saw_statement_ = false;
  bool duration_broken_ = false;
  bool aggregate_seen_ = false;  // in the predicate being evaluated
  int variant_index_ = 0;        // of the variant being evaluated
  std::string variant_name_;     // "latency=20ms"  // a bad `duration`: skip the checks against it
};

}  // namespace crazysim::dsl
