// The driver of the evaluator and the statements every context shares: let, for, if,
// at, import, sweep, and the header of a scenario.
#include "dsl/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

// Names a variable cannot take: they already mean something.
bool is_reserved(const std::string& name) {
  static const std::set<std::string> words = {
      "and", "or",     "not",   "implies", "during", "from",   "to",         "by",
      "at",  "in",     "of",    "fails",   "else",   "seeds",  "if",         "for",
      "let", "expect", "all",   "true",    "false",  "always", "eventually", "broadcast",
      "pi",  "drone",  "fleet", "import",  "sweep"};
  return words.count(name) > 0 || is_unit_name(name);
}

const std::vector<std::string>& keys_for(Context ctx) {
  static const std::vector<std::string> top = {
      "scenario",    "duration", "seed", "drone", "fleet", "world",  "radio",  "mocap",
      "positioning", "let",      "for",  "if",    "at",    "expect", "import", "sweep"};
  static const std::vector<std::string> world = {
      "gravity", "wind", "gusts", "ground", "obstacle", "sensor_noise", "let", "for", "if"};
  static const std::vector<std::string> radio = {
      "latency",   "uplink_latency",   "downlink_latency", "loss", "retries", "retry_interval",
      "bandwidth", "drones_per_radio", "outage",           "let",  "for",     "if"};
  static const std::vector<std::string> mocap = {"rate", "noise", "latency", "send", "let"};
  static const std::vector<std::string> drone = {"model",       "controller", "estimator", "mass",
                                                 "radio",       "param",      "yaw",       "mocap",
                                                 "positioning", "let",        "for",       "if"};
  static const std::vector<std::string> at = {"let", "for", "if"};
  static const std::vector<std::string> import = {
      "let", "drone", "fleet", "world", "radio", "mocap", "positioning", "import", "for", "if"};
  switch (ctx) {
    case Context::Top:
      return top;
    case Context::World:
      return world;
    case Context::Radio:
      return radio;
    case Context::Mocap:
      return mocap;
    case Context::Drone:
    case Context::Fleet:
      return drone;
    case Context::At:
      return at;
    case Context::Import:
      return import;
  }
  return top;
}

const char* context_name(Context ctx) {
  switch (ctx) {
    case Context::Top:
      return "at the top of a scenario";
    case Context::World:
      return "in a `world` block";
    case Context::Radio:
      return "in a `radio` block";
    case Context::Mocap:
      return "in a `mocap` block";
    case Context::Drone:
      return "in a `drone` block";
    case Context::Fleet:
      return "in a `fleet` block";
    case Context::At:
      return "in an `at` block";
    case Context::Import:
      return "in an imported file";
  }
  return "here";
}

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// How a swept value reads in a variant name: "20ms", "3", "pid".
std::string variant_text(const Value& v) {
  switch (v.kind) {
    case Value::Kind::Number: {
      if (!v.unit_text.empty()) {
        if (auto u = find_unit(v.unit_text)) return format_number(v.num / u->to_si) + v.unit_text;
        // A compound unit: show it in SI.
        return format_number(v.num) + si_symbol(v.dim);
      }
      return format_number(v.num) + si_symbol(v.dim);
    }
    case Value::Kind::String:
      return v.str;
    case Value::Kind::Bool:
      return v.boolean ? "true" : "false";
    default:
      return "?";
  }
}

}  // namespace

std::vector<Scenario> evaluate(const ParsedFile& file, Reporter& reporter,
                               const ImportLoader& loader, const Limits& limits) {
  return Evaluator(file, reporter, loader, limits).run();
}

Evaluator::Evaluator(const ParsedFile& file, Reporter& reporter, const ImportLoader& loader,
                     const Limits& limits)
    : main_(file), reporter_(reporter), loader_(loader), limits_(limits) {}

void Evaluator::error(SourceRange where, const std::string& message, const std::string& help) {
  // An error every variant shares is reported once, plainly; one that only some
  // variants have says which.
  if (variant_index_ == 0 || reporter_.has(file_->name(), where, message)) {
    reporter_.error(*file_, where, message, help);
    return;
  }
  reporter_.error(*file_, where, message + " (in variant " + variant_name_ + ")", help);
}

bool Evaluator::step(SourceRange where) {
  if (out_of_steps_) return false;
  if (++steps_ > limits_.max_eval_steps) {
    out_of_steps_ = true;
    error(where,
          "the scenario takes too many evaluation steps (more than " +
              std::to_string(limits_.max_eval_steps) + ")",
          "shrink the loops or the sweeps");
    return false;
  }
  return true;
}

std::vector<Scenario> Evaluator::run() {
  file_ = main_.source.get();
  // Sweeps first: each one multiplies the variants.
  struct Sweep {
    std::string name;
    std::vector<Value> values;
  };
  std::vector<Sweep> sweeps;
  Scenario scratch;
  scenario_ = &scratch;
  for (const auto& s : main_.syntax.statements) {
    if (s->kind != ast::Stmt::Kind::Setting || s->keyword != "sweep") continue;
    if (!s->main || s->main->kind != ast::Expr::Kind::Name) {
      error(s->main ? s->main->where : s->where, "`sweep` needs a name to sweep",
            "write `sweep latency in [0 ms, 20 ms]` or `sweep seed in 1..10`");
      continue;
    }
    const ast::Clause* in = nullptr;
    for (const auto& c : s->clauses)
      if (c.keyword == "in") in = &c;
    if (!in || s->clauses.size() != 1 || s->assign || s->has_block) {
      error(s->where, "`sweep` needs `in` and a list of values",
            "write `sweep " + s->main->text + " in [1, 2, 3]`");
      continue;
    }
    std::string name = s->main->text;
    if (name != "seed" && is_reserved(name)) {
      error(s->main->where, "`" + name + "` is reserved and cannot be swept", "pick another name");
      continue;
    }
    bool duplicate = false;
    for (const auto& w : sweeps) duplicate = duplicate || w.name == name;
    if (duplicate) {
      error(s->main->where, "`" + name + "` is already swept", "merge the two value lists");
      continue;
    }
    Value list = eval(*in->value);
    if (!list.ok()) continue;
    Sweep sw{name, {}};
    if (list.kind == Value::Kind::Range) {
      auto lo = whole_number(list.items[0], "a swept range");
      auto hi = whole_number(list.items[1], "a swept range");
      if (!lo || !hi) continue;
      if (*hi < *lo || static_cast<long>(*hi) - *lo >= limits_.max_variants) {
        error(list.where, "a swept range needs between 1 and " +
                              std::to_string(limits_.max_variants) + " values");
        continue;
      }
      for (int i = *lo; i <= *hi; ++i)
        sw.values.push_back(Value::number(i, Dim::none(), list.where));
    } else if (list.kind == Value::Kind::List && !list.items.empty()) {
      sw.values = list.items;
      for (const auto& v : sw.values) {
        if (v.kind != Value::Kind::Number && v.kind != Value::Kind::String &&
            v.kind != Value::Kind::Bool)
          error(v.where,
                "a swept value is a number, a string or a truth value, got " + describe_value(v));
      }
    } else {
      error(list.where, "`sweep` needs a non-empty list `[a, b]` or a range `1..10`, got " +
                            describe_value(list));
      continue;
    }
    if (name == "seed") {
      seed_swept_ = true;
      for (const auto& v : sw.values) {
        auto n = whole_number(v, "a seed");
        if (n && *n < 0) error(v.where, "a seed cannot be negative");
      }
    }
    sweeps.push_back(std::move(sw));
  }
  if (reporter_.has_errors()) {
    // A broken sweep would multiply every later error: report the rest once, unswept.
    sweeps.clear();
  }
  std::size_t count = 1;
  for (const auto& sw : sweeps) {
    count *= sw.values.size();
    if (count > static_cast<std::size_t>(limits_.max_variants)) {
      error(main_.syntax.statements.empty() ? SourceRange{} : SourceRange{},
            "the sweeps make more than " + std::to_string(limits_.max_variants) + " variants",
            "sweep fewer values");
      count = 0;
      break;
    }
  }
  std::vector<Scenario> out;
  if (count == 0) return out;
  for (std::size_t k = 0; k < count; ++k) {
    std::vector<Binding> bindings;
    std::string name;
    std::size_t rest = k;
    // The last sweep varies fastest.
    std::vector<std::size_t> pick(sweeps.size());
    for (std::size_t i = sweeps.size(); i-- > 0;) {
      pick[i] = rest % sweeps[i].values.size();
      rest /= sweeps[i].values.size();
    }
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      const Value& v = sweeps[i].values[pick[i]];
      bindings.push_back({sweeps[i].name, v});
      if (!name.empty()) name += ",";
      name += sweeps[i].name + "=" + variant_text(v);
    }
    variant_index_ = static_cast<int>(k);
    variant_name_ = name;
    out.push_back(run_variant(bindings, name));
    if (out_of_steps_ || reporter_.full()) break;
  }
  return out;
}

Scenario Evaluator::run_variant(const std::vector<Binding>& bindings, const std::string& variant) {
  Scenario sc;
  sc.file = main_.source->name();
  sc.variant = variant;
  sc.radios.push_back(RadioProfile{});
  scenario_ = &sc;
  file_ = main_.source.get();
  scopes_.clear();
  scopes_.emplace_back();
  for (const auto& b : bindings) {
    if (b.name == "seed" && b.value.kind == Value::Kind::Number && b.value.num >= 0)
      sc.seed = static_cast<std::uint64_t>(b.value.num);
    scopes_.back().push_back(b);
  }
  now_.reset();
  block_drones_.clear();
  block_radio_ = nullptr;
  block_positioning_ = nullptr;
  import_depth_ = 0;
  import_stack_ = {main_.source->name()};
  expectation_lines_.clear();
  trajectory_ids_.clear();
  drone_names_.clear();
  time_checks_.clear();
  all_uses_.clear();
  seen_settings_.clear();
  saw_statement_ = false;
  duration_broken_ = false;
  saw_seed_share_ = false;
  exec_block(main_.syntax.statements, Context::Top);
  file_ = main_.source.get();
  finish_checks();
  std::stable_sort(sc.timeline.begin(), sc.timeline.end(),
                   [](const Command& a, const Command& b) { return a.time < b.time; });
  scenario_ = nullptr;
  return sc;
}

void Evaluator::finish_checks() {
  Scenario& sc = *scenario_;
  const std::string& name = main_.source->name();
  if (main_.syntax.statements.empty() && !reporter_.has_errors()) {
    reporter_.file_error(name, "the file is empty",
                         "a scenario needs at least `scenario \"title\"`, a drone and a command");
    return;
  }
  if (sc.drones.empty() && !reporter_.has_errors()) {
    reporter_.file_error(name, "the scenario has no drone",
                         "declare one: `drone cf1 at (0, 0, 0) m`");
  }
  for (const auto& check : time_checks_) {
    if (!duration_broken_ && check.time > sc.duration) {
      file_ = check.file;
      error(check.where,
            check.what + " is after the end of the scenario (" +
                format_quantity(time_to_seconds(sc.duration), Dim::time()) + ")",
            "lengthen `duration` or move it earlier");
    }
  }
  for (const auto& use : all_uses_) {
    if (use.drones < sc.drones.size()) {
      const DroneSpec& later = sc.drones[use.drones];
      file_ = use.file;
      error(use.where,
            "`all` here means the " + std::to_string(use.drones) + " drone" +
                (use.drones == 1 ? "" : "s") + " declared so far, not `" + later.name +
                "` declared on line " + std::to_string(later.where.line),
            "declare every drone before the first use of `all`");
      break;
    }
  }
  file_ = main_.source.get();
  if (saw_seed_share_ && !seed_swept_) {
    file_ = seed_share_file_;
    error(seed_share_where_, "`in ... of seeds` needs a sweep over the seed",
          "add `sweep seed in 1..20`");
    file_ = main_.source.get();
  }
}

void Evaluator::exec_block(const ast::Block& block, Context ctx) {
  for (const auto& s : block) {
    if (out_of_steps_ || reporter_.full()) return;
    exec(*s, ctx);
  }
}

void Evaluator::exec(const ast::Stmt& s, Context ctx) {
  if (!step(s.where)) return;
  saw_statement_ = true;
  switch (s.kind) {
    case ast::Stmt::Kind::Setting:
      exec_setting(s, ctx);
      return;
    case ast::Stmt::Kind::Command:
      if (ctx != Context::At) {
        error(s.where, "a command needs a time",
              "write it after `at`: `at 1 s: " +
                  file_->text().substr(s.call->begin,
                                       std::min<std::size_t>(s.call->end - s.call->begin, 60)) +
                  "`");
        return;
      }
      exec_command(s);
      return;
    case ast::Stmt::Kind::At:
      if (ctx != Context::Top) {
        error(s.where, std::string("`at` cannot appear ") + context_name(ctx),
              ctx == Context::At ? "one `at` holds commands; put the inner ones at top level"
                                 : "put `at` at top level");
        return;
      }
      exec_at(s, ctx);
      return;
    case ast::Stmt::Kind::If:
      exec_if(s, ctx);
      return;
    case ast::Stmt::Kind::Expect:
      if (ctx != Context::Top) {
        error(s.where, std::string("`expect` cannot appear ") + context_name(ctx),
              "put expectations at top level");
        return;
      }
      exec_expect(s);
      return;
  }
}

void Evaluator::exec_setting(const ast::Stmt& s, Context ctx) {
  const std::string& k = s.keyword;
  if (k == "let") return exec_let(s);
  if (k == "for") return exec_for(s, ctx);
  if (k == "import") return exec_import(s, ctx);
  if (k == "sweep") {
    if (ctx != Context::Top || scopes_.size() != 1 || import_depth_ > 0)
      error(s.where, "`sweep` belongs at the top level of the scenario file",
            "move it out of the block");
    return;  // bound before the variant ran
  }
  const auto& keys = keys_for(ctx);
  bool known = std::find(keys.begin(), keys.end(), k) != keys.end();
  if (known) {
    switch (ctx) {
      case Context::Top:
      case Context::Import:
        return exec_top_setting(s);
      case Context::World:
        return exec_world_setting(s);
      case Context::Radio:
        return exec_radio_setting(s, *block_radio_);
      case Context::Mocap:
        return exec_mocap_setting(s, *block_positioning_);
      case Context::Drone:
      case Context::Fleet:
        return exec_drone_setting(s);
      case Context::At:
        break;
    }
  }
  // Known elsewhere: say where it belongs.
  for (Context other :
       {Context::Top, Context::World, Context::Radio, Context::Mocap, Context::Drone}) {
    const auto& ok = keys_for(other);
    if (std::find(ok.begin(), ok.end(), k) != ok.end()) {
      std::string help = other == Context::Top ? "move it to the top level"
                                               : std::string("it belongs ") + context_name(other);
      if (ctx == Context::Import && other == Context::Top)
        help =
            "an imported file holds definitions; move `" + k + "` to the scenario that imports it";
      error(s.where, "`" + k + "` cannot appear " + context_name(ctx), help);
      return;
    }
  }
  std::string near = closest_name(k, keys);
  if (ctx == Context::Top && near.empty()) near = closest_name(k, {"expect", "at"});
  std::string what = ctx == Context::Top ? "unknown statement `" + k + "`"
                                         : "unknown setting `" + k + "` " + context_name(ctx);
  error(s.where, what,
        near.empty() ? std::string(ctx == Context::Top ? "statements are " : "settings here are ") +
                           list_names(keys, 20)
                     : "the closest known one is `" + near + "`");
}

void Evaluator::exec_top_setting(const ast::Stmt& s) {
  const std::string& k = s.keyword;
  auto once = [&]() {
    for (const auto& seen : seen_settings_) {
      if (seen.key == k && seen.owner == nullptr) {
        error(s.where, "`" + k + "` is already set on line " + std::to_string(seen.where.line),
              "keep one of them");
        return false;
      }
    }
    seen_settings_.push_back({k, nullptr, s.where});
    return true;
  };
  auto need_main = [&](const std::string& example) {
    if (!s.main) {
      error(s.where, "`" + k + "` needs a value", "write `" + example + "`");
      return false;
    }
    if (!s.clauses.empty() || s.assign || s.has_block) {
      error(s.where, "`" + k + "` takes one value", "write `" + example + "`");
      return false;
    }
    return true;
  };
  if (k == "scenario") {
    if (!need_main("scenario \"title\"") || !once()) return;
    if (auto t = text(eval(*s.main), "`scenario`")) scenario_->title = *t;
    return;
  }
  if (k == "duration") {
    if (!need_main("duration 10 s") || !once()) return;
    duration_broken_ = true;
    Value v = eval(*s.main);
    auto t = quantity(v, Dim::time(), "a duration");
    if (!t) return;
    if (*t <= 0) {
      error(s.main->where, "a duration must be positive, got " + format_quantity(*t, Dim::time()),
            "write e.g. `duration 10 s`");
      return;
    }
    if (*t > 1e6) {
      error(s.main->where, "a duration of " + format_quantity(*t, Dim::time()) + " is too long",
            "a scenario lasts at most 1000000 s");
      return;
    }
    scenario_->duration = seconds_to_time(*t);
    duration_broken_ = false;
    return;
  }
  if (k == "seed") {
    if (!need_main("seed 1") || !once()) return;
    if (seed_swept_) {
      error(s.where, "the seed is swept; `seed` would override the sweep", "remove `seed`");
      return;
    }
    auto n = quantity(eval(*s.main), Dim::none(), "a seed");
    if (!n) return;
    if (*n < 0 || *n != std::floor(*n) || *n > 1.8e19) {
      error(s.main->where, "a seed is a whole number from 0, got " + format_number(*n));
      return;
    }
    scenario_->seed = static_cast<std::uint64_t>(*n);
    return;
  }
  if (k == "drone") return exec_drone(s);
  if (k == "fleet") return exec_fleet(s);
  if (k == "world") {
    if (!s.has_block || s.main || !s.clauses.empty()) {
      error(s.where, "`world` takes a block", "write `world { wind 1 m/s from 90 deg }`");
      return;
    }
    exec_block(s.block, Context::World);
    return;
  }
  if (k == "radio") return exec_radio(s);
  if (k == "mocap" || k == "positioning") return exec_positioning(s, scenario_->positioning);
}

void Evaluator::exec_let(const ast::Stmt& s) {
  if (!s.main || s.main->kind != ast::Expr::Kind::Name || !s.assign || !s.clauses.empty() ||
      s.has_block) {
    error(s.main ? s.main->where : s.where, "`let` needs a name and a value",
          "write `let height = 1 m`");
    return;
  }
  const std::string& name = s.main->text;
  if (is_unit_name(name)) {
    error(s.main->where, "`" + name + "` is a unit and cannot name a value", "pick another name");
    return;
  }
  if (is_reserved(name)) {
    error(s.main->where, "`" + name + "` is reserved and cannot name a value", "pick another name");
    return;
  }
  if (drone_names_.count(name)) {
    error(s.main->where, "`" + name + "` already names a drone or fleet", "pick another name");
    return;
  }
  if (scopes_.back().find(name)) {
    error(s.main->where, "`" + name + "` is already defined", "pick another name");
    return;
  }
  Value v = eval(*s.assign);
  // An invalid value is bound too, so that later uses stay silent instead of cascading.
  bind(name, std::move(v), s.main->where);
}

void Evaluator::exec_for(const ast::Stmt& s, Context ctx) {
  const ast::Clause* in = nullptr;
  for (const auto& c : s.clauses)
    if (c.keyword == "in") in = &c;
  if (!s.main || s.main->kind != ast::Expr::Kind::Name || !in || s.clauses.size() != 1 ||
      !s.has_block || s.assign) {
    error(s.where, "`for` needs a name, `in`, values and a block", "write `for i in 1..4 { ... }`");
    return;
  }
  const std::string& name = s.main->text;
  if (is_reserved(name)) {
    error(s.main->where, "`" + name + "` is reserved and cannot name a value", "pick another name");
    return;
  }
  Value over = eval(*in->value);
  if (!over.ok()) return;
  std::vector<Value> items;
  if (over.kind == Value::Kind::Range) {
    auto lo = whole_number(over.items[0], "a loop range");
    auto hi = lo ? whole_number(over.items[1], "a loop range") : std::nullopt;
    if (!lo || !hi) return;
    long n = static_cast<long>(*hi) - *lo + 1;
    if (n > limits_.max_loop_iterations) {
      error(in->value->where,
            "the loop runs " + std::to_string(n) + " times, more than the limit of " +
                std::to_string(limits_.max_loop_iterations),
            "loop over fewer values");
      return;
    }
    for (int i = *lo; i <= *hi; ++i)
      items.push_back(Value::number(i, Dim::none(), in->value->where));
  } else if (over.kind == Value::Kind::List || over.kind == Value::Kind::Tuple) {
    items = over.items;
  } else if (over.kind == Value::Kind::Drones) {
    for (int d : over.drones) {
      Value v;
      v.kind = Value::Kind::Drones;
      v.drones = {d};
      v.str = scenario_->drones[d].name;
      v.where = in->value->where;
      items.push_back(v);
    }
  } else {
    error(in->value->where,
          "`for` loops over a range, a list or drones, got " + describe_value(over));
    return;
  }
  if (static_cast<long>(items.size()) > limits_.max_loop_iterations) {
    error(in->value->where,
          "the loop runs more than " + std::to_string(limits_.max_loop_iterations) + " times");
    return;
  }
  for (auto& item : items) {
    long before = reporter_.attempts();
    scopes_.emplace_back();
    scopes_.back().push_back({name, item});
    exec_block(s.block, ctx);
    scopes_.pop_back();
    if (out_of_steps_ || reporter_.full()) return;
    // An iteration that went wrong would most likely go wrong the same way again: its
    // errors are reported once, and a long loop does not spend its time repeating them.
    if (reporter_.attempts() != before) return;
  }
}

void Evaluator::exec_if(const ast::Stmt& s, Context ctx) {
  auto cond = truth(eval(*s.main), "`if`");
  if (!cond) return;
  scopes_.emplace_back();
  if (*cond)
    exec_block(s.block, ctx);
  else if (s.has_else)
    exec_block(s.else_block, ctx);
  scopes_.pop_back();
}

void Evaluator::exec_at(const ast::Stmt& s, Context ctx) {
  Value v = eval(*s.main);
  auto t = time_value(v, "the time of `at`");
  if (!t) return;
  time_checks_.push_back(
      {*t, s.main->where, file_, "`at " + format_quantity(time_to_seconds(*t), Dim::time()) + "`"});
  auto saved = now_;
  now_ = *t;
  scopes_.emplace_back();
  exec_block(s.block, Context::At);
  scopes_.pop_back();
  now_ = saved;
}

void Evaluator::exec_import(const ast::Stmt& s, Context ctx) {
  if (ctx != Context::Top && ctx != Context::Import) {
    error(s.where, std::string("`import` cannot appear ") + context_name(ctx),
          "put it at top level");
    return;
  }
  if (!s.main || s.main->kind != ast::Expr::Kind::String || !s.clauses.empty() || s.assign ||
      s.has_block) {
    error(s.main ? s.main->where : s.where, "`import` needs a file name in quotes",
          "write `import \"common.scn\"`");
    return;
  }
  if (import_depth_ >= limits_.max_import_depth) {
    error(s.main->where,
          "imports nest too deeply (more than " + std::to_string(limits_.max_import_depth) + ")");
    return;
  }
  const ParsedFile* imported = loader_ ? loader_(s.main->text, *file_, s.main->where) : nullptr;
  if (!imported) return;
  const std::string& name = imported->source->name();
  if (std::find(import_stack_.begin(), import_stack_.end(), name) != import_stack_.end()) {
    error(s.main->where,
          "`" + s.main->text + "` imports itself (through " + import_stack_.back() + ")",
          "remove the circular import");
    return;
  }
  const SourceFile* saved = file_;
  import_stack_.push_back(name);
  ++import_depth_;
  file_ = imported->source.get();
  exec_block(imported->syntax.statements, Context::Import);
  file_ = saved;
  --import_depth_;
  import_stack_.pop_back();
}

}  // namespace crazysim::dsl
