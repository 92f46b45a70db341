// The driver of the evaluator and the statements every context shares: let, for, if,
// at, import, the header of a scenario; and the end-of-variant checks. The other parts
// (dsl/evaluator_*.h) each own one concern and are handed the state they need.
#include "dsl/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "dsl/evaluator_commands.h"
#include "dsl/evaluator_drones.h"
#include "dsl/evaluator_expect.h"
#include "dsl/evaluator_expr.h"
#include "dsl/evaluator_state.h"
#include "dsl/evaluator_sweeps.h"
#include "dsl/evaluator_world.h"
#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

const std::vector<std::string>& keys_for(Context ctx) {
  static const std::vector<std::string> top = {
      "scenario",    "duration", "seed", "drone", "fleet", "world",  "radio",  "mocap",
      "positioning", "let",      "for",  "if",    "at",    "expect", "import", "sweep"};
  static const std::vector<std::string> world = {
      "gravity", "wind", "gusts", "ground", "obstacle", "room", "sensor_noise", "let", "for", "if"};
  static const std::vector<std::string> radio = {
      "latency",   "uplink_latency",   "downlink_latency", "loss", "retries", "retry_interval",
      "bandwidth", "drones_per_radio", "outage",           "let",  "for",     "if"};
  static const std::vector<std::string> mocap = {"rate", "noise", "latency", "send", "let"};
  static const std::vector<std::string> drone = {
      "model", "controller", "estimator", "mass",        "radio",   "param", "stored",
      "yaw",   "mocap",      "app",       "positioning", "battery", "let",   "for",
      "if",    "firmware",   "config",    "set",         "deck"};
  static const std::vector<std::string> battery = {"capacity", "charge", "let"};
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
    case Context::Battery:
      return battery;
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
    case Context::Battery:
      return "in a `battery` block";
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

}  // namespace

class Evaluator final : public BlockRunner {
 public:
  Evaluator(const ParsedFile& file, Reporter& reporter, const ImportLoader& loader,
            const Limits& limits)
      : main_(file),
        loader_(loader),
        diag_(reporter, limits),
        expr_(diag_, scopes_, state_, file.source.get()),
        world_(diag_, scopes_, state_, block_, expr_, *this),
        drones_(diag_, scopes_, state_, block_, expr_, world_, *this),
        commands_(diag_, scopes_, state_, block_, expr_),
        expect_(diag_, state_, expr_, file.source.get()) {}

  std::vector<Scenario> run();
  void exec_block(const ast::Block& block, Context ctx) override;
  const Diagnostics& diagnostics() const { return diag_; }

 private:
  Scenario run_variant(const std::vector<Scopes::Binding>& bindings, const std::string& variant);
  void exec(const ast::Stmt& s, Context ctx);
  void exec_setting(const ast::Stmt& s, Context ctx);
  void exec_top_setting(const ast::Stmt& s);
  void exec_let(const ast::Stmt& s);
  void exec_for(const ast::Stmt& s, Context ctx);
  void exec_if(const ast::Stmt& s, Context ctx);
  void exec_at(const ast::Stmt& s, Context ctx);
  void exec_import(const ast::Stmt& s, Context ctx);
  void finish_checks();
  void warn_untracked_setpoints();
  void warn_ukf_drones();
  void check_drones_start_in_free_space();
  void check_deck_slots();
  void warn_plan_past_the_end();
  void error(SourceRange where, const std::string& message, const std::string& help = "") {
    diag_.error(where, message, help);
  }

  const ParsedFile& main_;
  const ImportLoader& loader_;
  // The shared state (dsl/evaluator_state.h)...
  Diagnostics diag_;
  Scopes scopes_;
  VariantState state_;
  BlockTarget block_;
  SweepPlan plan_;
  struct Imports {
    int depth = 0;
    std::vector<std::string> stack;  // the files being imported, the scenario first
  } imports_;
  // ...and the parts that read and fill it.
  ExprEvaluator expr_;
  WorldEvaluator world_;
  DroneEvaluator drones_;
  CommandEvaluator commands_;
  ExpectEvaluator expect_;
};

std::vector<Scenario> evaluate(const ParsedFile& file, Reporter& reporter,
                               const ImportLoader& loader, const Limits& limits, Work* work) {
  Evaluator evaluator(file, reporter, loader, limits);
  std::vector<Scenario> out = evaluator.run();
  if (work) {
    work->eval_steps = evaluator.diagnostics().steps();
    work->eval_depth = evaluator.diagnostics().max_depth();
  }
  return out;
}

std::vector<Scenario> Evaluator::run() {
  diag_.set_file(main_.source.get());
  // Sweeps first: each one multiplies the variants.
  Scenario scratch;
  state_.scenario = &scratch;
  plan_ = collect_sweeps(main_.syntax, diag_, scopes_, expr_);
  std::vector<Scenario> out;
  for (std::size_t k = 0; k < plan_.variant_count; ++k) {
    std::string name;
    std::vector<Scopes::Binding> bindings = plan_.bindings(k, &name);
    diag_.set_variant(static_cast<int>(k), name);
    out.push_back(run_variant(bindings, name));
    if (diag_.stopped()) break;
  }
  return out;
}

Scenario Evaluator::run_variant(const std::vector<Scopes::Binding>& bindings,
                                const std::string& variant) {
  Scenario sc;
  sc.file = main_.source->name();
  sc.variant = variant;
  sc.radios.push_back(RadioProfile{});
  state_ = VariantState{};
  state_.scenario = &sc;
  diag_.set_file(main_.source.get());
  scopes_.reset();
  for (const auto& b : bindings) {
    if (b.name == "seed" && b.value.kind == Value::Kind::Number && b.value.num >= 0)
      sc.seed = static_cast<std::uint64_t>(b.value.num);
    scopes_.bind(b.name, b.value);
  }
  block_ = BlockTarget{};
  imports_ = Imports{0, {main_.source->name()}};
  exec_block(main_.syntax.statements, Context::Top);
  expect_.finish();
  diag_.set_file(main_.source.get());
  finish_checks();
  std::stable_sort(sc.timeline.begin(), sc.timeline.end(),
                   [](const Command& a, const Command& b) { return a.time < b.time; });
  state_.scenario = nullptr;
  return sc;
}

void Evaluator::finish_checks() {
  Scenario& sc = *state_.scenario;
  const std::string& name = main_.source->name();
  if (main_.syntax.statements.empty() && !diag_.reporter().has_errors()) {
    diag_.reporter().file_error(
        name, "the file is empty",
        "a scenario needs at least `scenario \"title\"`, a drone and a command");
    return;
  }
  if (sc.drones.empty() && !diag_.reporter().has_errors()) {
    diag_.reporter().file_error(name, "the scenario has no drone",
                                "declare one: `drone cf1 at (0, 0, 0) m`");
  }
  for (const auto& check : state_.time_checks) {
    if (!state_.duration_broken && check.time > sc.duration) {
      diag_.set_file(check.file);
      error(check.where,
            check.what + " is after the end of the scenario (" +
                format_quantity(time_to_seconds(sc.duration), Dim::time()) + ")",
            "lengthen `duration` or move it earlier");
    }
  }
  for (const auto& use : state_.all_uses) {
    if (use.drones < sc.drones.size()) {
      const DroneSpec& later = sc.drones[use.drones];
      diag_.set_file(use.file);
      error(use.where,
            "`all` here means the " + std::to_string(use.drones) + " drone" +
                (use.drones == 1 ? "" : "s") + " declared so far, not `" + later.name +
                "` declared on line " + std::to_string(later.where.line),
            "declare every drone before the first use of `all`");
      break;
    }
  }
  diag_.set_file(main_.source.get());
  warn_untracked_setpoints();
  warn_ukf_drones();
  check_drones_start_in_free_space();
  check_deck_slots();
  warn_plan_past_the_end();
  if (state_.saw_clearance && state_.scenario->world.obstacles.empty() &&
      !state_.scenario->world.room) {
    diag_.set_file(state_.clearance_file);
    error(state_.clearance_where,
          "`clearance` measures the distance to obstacles and the room's walls, and this world "
          "has none: it would hold whatever the drones do",
          "declare them in `world { }`: `room (6, 4, 3) m`, `obstacle box(min: .., max: ..)`; "
          "for the floor use `altitude`");
    diag_.set_file(main_.source.get());
  }
  if (state_.saw_seed_share && !plan_.seed_swept) {
    diag_.set_file(state_.seed_share_file);
    error(state_.seed_share_where, "`in ... of seeds` needs a sweep over the seed",
          "add `sweep seed in 1..20`");
    diag_.set_file(main_.source.get());
  }
}

// The real firmware's Mellinger controller tracks position setpoints only: fed the
// velocity setpoints of `hover` and `velocity`, it holds no position and drifts.
void Evaluator::warn_untracked_setpoints() {
  const Scenario& sc = *state_.scenario;
  for (const auto& c : sc.timeline) {
    const char* what = std::holds_alternative<Hover>(c.body)      ? "hover"
                       : std::holds_alternative<Velocity>(c.body) ? "velocity"
                                                                  : nullptr;
    if (!what) continue;
    std::vector<std::string> names;
    for (int d : c.targets)
      if (sc.drones[d].controller == ControllerKind::Mellinger) names.push_back(sc.drones[d].name);
    if (names.empty()) continue;
    diag_.warning(c.where,
                  std::string("`") + what + "` streams velocity setpoints, which the Mellinger " +
                      "controller of " + list_names(names, 4) + " does not track",
                  "the firmware's Mellinger controller follows position setpoints only; fly "
                  "these drones with `controller pid`, or use `go_to` or `follow`");
  }
}

// A takeoff, go_to or land that is still under way when the scenario ends: the flight is
// cut short (a student's `duration` too short for the plan), and what it was meant to reach
// is never judged.
void Evaluator::warn_plan_past_the_end() {
  const Scenario& sc = *state_.scenario;
  if (state_.duration_broken) return;
  const double end_s = time_to_seconds(sc.duration);
  for (const auto& c : sc.timeline) {
    const char* what = nullptr;
    double takes_s = 0;
    if (const auto* t = std::get_if<Takeoff>(&c.body); t && !t->velocity_mps) {
      what = "takeoff";
      takes_s = t->duration_s;
    } else if (const auto* l = std::get_if<Land>(&c.body); l && !l->velocity_mps) {
      what = "land";
      takes_s = l->duration_s;
    } else if (const auto* g = std::get_if<GoTo>(&c.body)) {
      what = "go_to";
      takes_s = g->duration_s;
    }
    const double at_s = time_to_seconds(c.time);
    if (!what || at_s > end_s || at_s + takes_s <= end_s + 1e-9) continue;
    diag_.warning(c.where,
                  std::string("`") + what + "` at " + format_quantity(at_s, Dim::time()) +
                      " takes " + format_quantity(takes_s, Dim::time()) + " and ends at " +
                      format_quantity(at_s + takes_s, Dim::time()) +
                      ", after the end of the scenario (" + format_quantity(end_s, Dim::time()) +
                      ")",
                  "the flight stops at the end, mid-command: lengthen `duration` to at least " +
                      format_quantity(at_s + takes_s, Dim::time()) + ", or start it earlier");
  }
}

// The real firmware's UKF fuses only a flow deck's ToF and flow and the barometer (no
// motion capture), and starts its estimate at the origin, level, facing +x (it has no
// initial-position params): elsewhere its drone flies wherever its dead reckoning takes it.
void Evaluator::warn_ukf_drones() {
  const Scenario& sc = *state_.scenario;
  std::vector<std::string> no_deck, off_origin;
  SourceRange first_no_deck, first_off_origin;
  for (const auto& d : sc.drones) {
    if (d.estimator != EstimatorKind::Ukf) continue;
    const PositioningSpec& p = d.positioning ? *d.positioning : sc.positioning;
    if (p.kind != PositioningSpec::Kind::FlowDeck) {
      if (no_deck.empty()) first_no_deck = d.where;
      no_deck.push_back(d.name);
    }
    if (d.position_m.x != 0 || d.position_m.y != 0 || d.position_m.z != 0 || d.yaw_rad != 0) {
      if (off_origin.empty()) first_off_origin = d.where;
      off_origin.push_back(d.name);
    }
  }
  if (!no_deck.empty())
    diag_.warning(first_no_deck,
                  "the UKF of " + list_names(no_deck, 4) +
                      " fuses no motion capture or perfect positioning: it dead-reckons",
                  "the firmware's UKF fuses a flow deck's ToF and flow and the barometer only; "
                  "give these drones `positioning flowdeck`, or fly them with `estimator kalman`");
  if (!off_origin.empty())
    diag_.warning(first_off_origin,
                  "the UKF of " + list_names(off_origin, 4) +
                      " starts its estimate at (0, 0, 0) m, yaw 0, not where the drone starts",
                  "the firmware's UKF has no initial position (Kalman has kalman.initialX/Y/Z): "
                  "its positions are relative to its start; start it at the origin with yaw 0");
}

// A drone cannot start inside a wall or an obstacle: the contact would throw it out at
// once (runtime/world/geometry.h has the same solids).
void Evaluator::check_drones_start_in_free_space() {
  const WorldSpec& w = state_.scenario->world;
  for (const auto& d : state_.scenario->drones) {
    const Vec3& p = d.position_m;
    if (w.room && (p.x <= w.room->min_m.x || p.x >= w.room->max_m.x || p.y <= w.room->min_m.y ||
                   p.y >= w.room->max_m.y || p.z >= w.room->max_m.z)) {
      error(d.where,
            "`" + d.name + "` starts outside the room declared on line " +
                std::to_string(w.room_where.line),
            "the room's interior is x " + format_quantity(w.room->min_m.x, Dim::length()) + " .. " +
                format_quantity(w.room->max_m.x, Dim::length()) + ", y " +
                format_quantity(w.room->min_m.y, Dim::length()) + " .. " +
                format_quantity(w.room->max_m.y, Dim::length()) + ", z 0 m .. " +
                format_quantity(w.room->max_m.z, Dim::length()));
      continue;
    }
    for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
      const Obstacle& o = w.obstacles[k];
      bool inside;
      if (o.shape == Obstacle::Shape::Cylinder) {
        const Cylinder& c = o.cylinder;
        inside = std::hypot(p.x - c.base_m.x, p.y - c.base_m.y) < c.radius_m && p.z >= c.base_m.z &&
                 p.z < c.base_m.z + c.height_m;
      } else {
        const Box& b = o.box;
        inside = p.x > b.min_m.x && p.x < b.max_m.x && p.y > b.min_m.y && p.y < b.max_m.y &&
                 p.z >= b.min_m.z && p.z < b.max_m.z;
      }
      if (!inside) continue;
      error(d.where,
            "`" + d.name + "` starts inside obstacle " + std::to_string(k + 1) + " (line " +
                std::to_string(o.where.line) + ")",
            "place it beside the obstacle, or on its top");
      break;
    }
  }
}

// The flow deck and the Z-ranger both mount under the drone, looking down: one or the other.
void Evaluator::check_deck_slots() {
  const Scenario& sc = *state_.scenario;
  for (const auto& d : sc.drones) {
    const PositioningSpec& p = d.positioning ? *d.positioning : sc.positioning;
    if (p.kind != PositioningSpec::Kind::FlowDeck) continue;
    for (const DeckSpec& deck : d.decks)
      if (deck.kind == DeckKind::Zranger)
        error(deck.where, "`" + d.name + "` has a flow deck: a Z-ranger cannot go under it too",
              "the flow deck has its own downward ToF (range.zrange); drop the Z-ranger");
  }
}

void Evaluator::exec_block(const ast::Block& block, Context ctx) {
  for (const auto& s : block) {
    if (diag_.stopped()) return;
    exec(*s, ctx);
  }
}

void Evaluator::exec(const ast::Stmt& s, Context ctx) {
  if (!diag_.step(s.where)) return;
  switch (s.kind) {
    case ast::Stmt::Kind::Setting:
      exec_setting(s, ctx);
      return;
    case ast::Stmt::Kind::Command:
      if (ctx != Context::At) {
        error(s.where, "a command needs a time",
              "write it after `at`: `at 1 s: " +
                  diag_.file().text().substr(
                      s.call->begin, std::min<std::size_t>(s.call->end - s.call->begin, 60)) +
                  "`");
        return;
      }
      commands_.exec_command(s);
      return;
    case ast::Stmt::Kind::At:
      if (ctx != Context::Top) {
        error(s.where, std::string("`at` cannot appear ") + context_name(ctx),
              ctx == Context::At       ? "one `at` holds commands; put the inner ones at top level"
              : ctx == Context::Import ? "an imported file holds definitions; move `at` to the "
                                         "scenario that imports it"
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
              ctx == Context::Import ? "an imported file holds definitions; move `expect` to "
                                       "the scenario that imports it"
                                     : "put expectations at top level");
        return;
      }
      expect_.exec_expect(s);
      return;
  }
}

void Evaluator::exec_setting(const ast::Stmt& s, Context ctx) {
  const std::string& k = s.keyword;
  if (k == "let") return exec_let(s);
  if (k == "for") return exec_for(s, ctx);
  if (k == "import") return exec_import(s, ctx);
  if (k == "sweep") {
    if (ctx != Context::Top || scopes_.depth() != 1 || imports_.depth > 0)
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
        return world_.exec_world_setting(s);
      case Context::Radio:
        return world_.exec_radio_setting(s, *block_.radio);
      case Context::Mocap:
        return world_.exec_mocap_setting(s, *block_.positioning);
      case Context::Drone:
      case Context::Fleet:
        return drones_.exec_drone_setting(s);
      case Context::Battery:
        return drones_.exec_battery_setting(s);
      case Context::At:
        break;
    }
  }
  // Known elsewhere: say where it belongs.
  for (Context other : {Context::Top, Context::World, Context::Radio, Context::Mocap,
                        Context::Drone, Context::Battery}) {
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
    for (const auto& seen : state_.seen_settings) {
      if (seen.key == k && seen.owner == nullptr) {
        error(s.where, "`" + k + "` is already set on line " + std::to_string(seen.where.line),
              "keep one of them");
        return false;
      }
    }
    state_.seen_settings.push_back({k, nullptr, s.where});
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
    if (auto t = expr_.text(expr_.eval(*s.main), "`scenario`")) state_.scenario->title = *t;
    return;
  }
  if (k == "duration") {
    if (!need_main("duration 10 s") || !once()) return;
    state_.duration_broken = true;
    Value v = expr_.eval(*s.main);
    auto t = expr_.quantity(v, Dim::time(), "a duration");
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
    state_.scenario->duration = seconds_to_time(*t);
    state_.duration_broken = false;
    return;
  }
  if (k == "seed") {
    if (!need_main("seed 1") || !once()) return;
    if (plan_.seed_swept) {
      error(s.where, "the seed is swept; `seed` would override the sweep", "remove `seed`");
      return;
    }
    auto n = expr_.quantity(expr_.eval(*s.main), Dim::none(), "a seed");
    if (!n) return;
    if (*n < 0 || *n != std::floor(*n) || *n > 1.8e19) {
      error(s.main->where, "a seed is a whole number from 0, got " + format_number(*n));
      return;
    }
    state_.scenario->seed = static_cast<std::uint64_t>(*n);
    return;
  }
  if (k == "drone") return drones_.exec_drone(s);
  if (k == "fleet") return drones_.exec_fleet(s);
  if (k == "world") {
    if (!s.has_block || s.main || !s.clauses.empty()) {
      error(s.where, "`world` takes a block", "write `world { wind 1 m/s from 90 deg }`");
      return;
    }
    exec_block(s.block, Context::World);
    return;
  }
  if (k == "radio") return world_.exec_radio(s);
  if (k == "mocap" || k == "positioning")
    return world_.exec_positioning(s, state_.scenario->positioning);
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
  if (is_reserved_name(name)) {
    error(s.main->where, "`" + name + "` is reserved and cannot name a value", "pick another name");
    return;
  }
  if (state_.drone_names.count(name)) {
    error(s.main->where, "`" + name + "` already names a drone or fleet", "pick another name");
    return;
  }
  if (scopes_.bound_here(name)) {
    error(s.main->where, "`" + name + "` is already defined", "pick another name");
    return;
  }
  Value v = expr_.eval(*s.assign);
  // An invalid value is bound too, so that later uses stay silent instead of cascading.
  scopes_.bind(name, std::move(v));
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
  if (is_reserved_name(name)) {
    error(s.main->where, "`" + name + "` is reserved and cannot name a value", "pick another name");
    return;
  }
  Value over = expr_.eval(*in->value);
  if (!over.ok()) return;
  std::vector<Value> items;
  if (over.kind == Value::Kind::Range && over.items.size() == 3) {
    auto stepped = expr_.stepped_values(over, "the loop range", diag_.limits().max_loop_iterations);
    if (!stepped) return;
    items = std::move(*stepped);
  } else if (over.kind == Value::Kind::Range) {
    auto lo = expr_.whole_number(over.items[0], "a loop range");
    auto hi = lo ? expr_.whole_number(over.items[1], "a loop range") : std::nullopt;
    if (!lo || !hi) return;
    long n = static_cast<long>(*hi) - *lo + 1;
    if (n > diag_.limits().max_loop_iterations) {
      error(in->value->where,
            "the loop runs " + std::to_string(n) + " times, more than the limit of " +
                std::to_string(diag_.limits().max_loop_iterations),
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
      v.str = state_.scenario->drones[d].name;
      v.where = in->value->where;
      items.push_back(v);
    }
  } else {
    error(in->value->where,
          "`for` loops over a range, a list or drones, got " + describe_value(over));
    return;
  }
  if (static_cast<long>(items.size()) > diag_.limits().max_loop_iterations) {
    error(in->value->where, "the loop runs more than " +
                                std::to_string(diag_.limits().max_loop_iterations) + " times");
    return;
  }
  for (auto& item : items) {
    long before = diag_.reporter().attempts();
    {
      Scopes::Block scope(scopes_);
      scopes_.bind(name, item);
      exec_block(s.block, ctx);
    }
    if (diag_.stopped()) return;
    // An iteration that went wrong would most likely go wrong the same way again: its
    // errors are reported once, and a long loop does not spend its time repeating them.
    if (diag_.reporter().attempts() != before) return;
  }
}

void Evaluator::exec_if(const ast::Stmt& s, Context ctx) {
  auto cond = expr_.truth(expr_.eval(*s.main), "`if`");
  if (!cond) return;
  Scopes::Block scope(scopes_);
  if (*cond)
    exec_block(s.block, ctx);
  else if (s.has_else)
    exec_block(s.else_block, ctx);
}

void Evaluator::exec_at(const ast::Stmt& s, Context ctx) {
  Value v = expr_.eval(*s.main);
  auto t = expr_.time_value(v, "the time of `at`");
  if (!t) return;
  state_.time_checks.push_back({*t, s.main->where, diag_.file_ptr(),
                                "`at " + format_quantity(time_to_seconds(*t), Dim::time()) + "`"});
  auto saved = block_.now;
  block_.now = *t;
  {
    Scopes::Block scope(scopes_);
    exec_block(s.block, Context::At);
  }
  block_.now = saved;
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
  if (imports_.depth >= diag_.limits().max_import_depth) {
    error(s.main->where, "imports nest too deeply (more than " +
                             std::to_string(diag_.limits().max_import_depth) + ")");
    return;
  }
  const ParsedFile* imported =
      loader_ ? loader_(s.main->text, diag_.file(), s.main->where) : nullptr;
  if (!imported) return;
  const std::string& name = imported->source->name();
  if (std::find(imports_.stack.begin(), imports_.stack.end(), name) != imports_.stack.end()) {
    error(s.main->where,
          "`" + s.main->text + "` imports itself (through " + imports_.stack.back() + ")",
          "remove the circular import");
    return;
  }
  const SourceFile* saved = diag_.file_ptr();
  imports_.stack.push_back(name);
  ++imports_.depth;
  diag_.set_file(imported->source.get());
  exec_block(imported->syntax.statements, Context::Import);
  diag_.set_file(saved);
  --imports_.depth;
  imports_.stack.pop_back();
}

}  // namespace crazysim::dsl
