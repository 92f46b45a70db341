// The state the parts of the evaluator share, grouped by what it is about: the
// diagnostics of the statement being evaluated, the names in scope, the block the
// statement sits in, and what one variant has built so far. Each part of the evaluator
// (dsl/evaluator_*.h) is handed the objects it needs, and nothing else.
#pragma once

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
#include "dsl/value.h"

namespace crazysim::dsl {

// What a block's statements configure; settings are looked up per context.
enum class Context { Top, World, Radio, Mocap, Drone, Fleet, Battery, At, Import };

// "3 m", "0.02 s", "4": a value in SI with its unit, for messages.
std::string format_quantity(double si, Dim dim);

// Reports the errors of the file being evaluated and counts evaluation steps.
class Diagnostics {
 public:
  Diagnostics(Reporter& reporter, const Limits& limits) : reporter_(reporter), limits_(limits) {}

  // An error every variant shares is reported once, plainly; one that only some
  // variants have says which.
  void error(SourceRange where, const std::string& message, const std::string& help = "");
  // A warning at `where`: reported, but the scenario still runs.
  void warning(SourceRange where, const std::string& message, const std::string& help = "");
  // Counts an evaluation step; false once over the limit (which is reported once).
  bool step(SourceRange where);
  // True once evaluation should stop: out of steps, or too many errors.
  bool stopped() const { return out_of_steps_ || too_deep_ || reporter_.full(); }
  bool out_of_steps() const { return out_of_steps_; }

  // The recursion budget of the evaluator (Limits::max_eval_depth), taken before each
  // recursive step into a subexpression or a subformula: `ok()` is false once over it (then
  // reported once, and evaluation stops). Chains do not recurse (ExprEvaluator::eval), so
  // the depth follows the nesting the parser bounds, never the length of an expression.
  class Depth {
   public:
    explicit Depth(Diagnostics& d) : d_(d) { ++d_.depth_; }
    ~Depth() { --d_.depth_; }
    Depth(const Depth&) = delete;
    Depth& operator=(const Depth&) = delete;
    bool ok(SourceRange where) { return d_.within_depth(where); }

   private:
    Diagnostics& d_;
  };
  // The deepest the evaluator has recursed so far (tests count work with it).
  int max_depth() const { return max_depth_; }
  long steps() const { return steps_; }

  // The file of the statement being evaluated (the main file or an imported one).
  const SourceFile& file() const { return *file_; }
  const SourceFile* file_ptr() const { return file_; }
  void set_file(const SourceFile* file) { file_ = file; }
  void set_variant(int index, std::string name) {
    variant_index_ = index;
    variant_name_ = std::move(name);
  }
  Reporter& reporter() { return reporter_; }
  const Limits& limits() const { return limits_; }

  // While one lives, errors are counted but not reported: for a trial evaluation whose
  // errors the real one reports (the `let`s a sweep may read, before the variants run).
  class Muted {
   public:
    explicit Muted(Diagnostics& d) : d_(d), was_(d.muted_) { d_.muted_ = true; }
    ~Muted() { d_.muted_ = was_; }
    Muted(const Muted&) = delete;
    Muted& operator=(const Muted&) = delete;

   private:
    Diagnostics& d_;
    bool was_;
  };
  long muted_errors() const { return muted_errors_; }

 private:
  Reporter& reporter_;
  Limits limits_;
  const SourceFile* file_ = nullptr;
  bool within_depth(SourceRange where);

  long steps_ = 0;  // over all variants
  bool out_of_steps_ = false;
  int depth_ = 0;      // of the recursion under way (Depth)
  int max_depth_ = 0;  // the deepest so far
  bool too_deep_ = false;
  bool muted_ = false;
  long muted_errors_ = 0;
  int variant_index_ = 0;     // of the variant being evaluated
  std::string variant_name_;  // "latency=20ms"
};

// The values bound by `let`, `for` and sweeps, innermost block last.
class Scopes {
 public:
  struct Binding {
    std::string name;
    Value value;
  };

  const Value* lookup(const std::string& name) const;
  // True when `name` is bound in the innermost block.
  bool bound_here(const std::string& name) const { return scopes_.back().find(name); }
  void bind(const std::string& name, Value v);
  void push() { scopes_.emplace_back(); }
  void pop() { scopes_.pop_back(); }
  void reset() {
    scopes_.clear();
    scopes_.emplace_back();
  }
  std::size_t depth() const { return scopes_.size(); }
  // Every bound name, outermost first, for "the closest known name" hints.
  std::vector<std::string> names() const;

  // Opens a block's scope for as long as it lives.
  class Block {
   public:
    explicit Block(Scopes& s) : s_(s) { s_.push(); }
    ~Block() { s_.pop(); }
    Block(const Block&) = delete;
    Block& operator=(const Block&) = delete;

   private:
    Scopes& s_;
  };

 private:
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
  };
  std::vector<Scope> scopes_{1};
};

// Where the statement being evaluated sits: the time of its `at`, the drones, radio
// profile or positioning of the block around it.
struct BlockTarget {
  std::optional<SimTime> now;              // inside `at`
  std::vector<int> drones;                 // inside a drone or fleet block
  RadioProfile* radio = nullptr;           // inside a radio block
  PositioningSpec* positioning = nullptr;  // inside a mocap block
};

// A time that must not be after the end of the scenario, checked once `duration` is known.
struct TimeCheck {
  SimTime time;
  SourceRange where;
  const SourceFile* file;
  std::string what;
};

// `all` means the drones declared so far: later ones would be missed.
struct AllUse {
  std::size_t drones;
  SourceRange where;
  const SourceFile* file;
};

// A setting that may be given once (`duration`, the default `radio`).
struct SeenSetting {
  std::string key;
  const void* owner;
  SourceRange where;
};

// What one variant has built so far, and the checks left for its end.
struct VariantState {
  Scenario* scenario = nullptr;
  std::map<std::string, SourceRange> drone_names;  // drones and fleets, declared or attempted
  std::vector<std::shared_ptr<TrajectorySpec>> trajectory_ids;  // index = Scenario::trajectories
  std::map<std::string, int> expectation_lines;                 // default names already used
  std::vector<TimeCheck> time_checks;
  std::vector<AllUse> all_uses;
  std::vector<SeenSetting> seen_settings;
  bool duration_broken = false;  // a bad `duration`: skip the checks against it
  bool saw_clearance = false;    // a `clearance` signal, first seen at:
  SourceRange clearance_where;
  const SourceFile* clearance_file = nullptr;
  bool saw_seed_share = false;  // `in ... of seeds`, first seen at:
  SourceRange seed_share_where;
  const SourceFile* seed_share_file = nullptr;

  Scenario& sc() { return *scenario; }
};

// Runs the statements of a block in a context (the statement part of the evaluator);
// the world, radio, drone and fleet parts hand their blocks back to it.
class BlockRunner {
 public:
  virtual void exec_block(const ast::Block& block, Context ctx) = 0;

 protected:
  ~BlockRunner() = default;
};

}  // namespace crazysim::dsl
