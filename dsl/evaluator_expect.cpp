// Expectations: formulas over signals, with time windows and quantifiers over drones.
#include "dsl/evaluator_expect.h"

#include <algorithm>
#include <cmath>

#include "dsl/call_args.h"
#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

// How a signal takes its arguments.
enum class Shape {
  OneDrone,  // name(D)
  Pair,      // distance(a, b)
  Point,     // distance_to(D, (x, y, z) m)
  Box,       // inside(D, box(...))
  Named,     // log(D, "group.name"), param(D, "group.name")
  Set,       // separation(D [, among: flying])
};

struct SignalInfo {
  const char* name;
  SignalKind kind;
  Dim dim;
  bool is_bool;
  Shape shape;
};

const std::vector<SignalInfo>& signal_table() {
  static const std::vector<SignalInfo> table = {
      {"altitude", SignalKind::Altitude, Dim::length(), false, Shape::OneDrone},
      {"speed", SignalKind::Speed, Dim::speed(), false, Shape::OneDrone},
      {"vertical_speed", SignalKind::VerticalSpeed, Dim::speed(), false, Shape::OneDrone},
      {"horizontal_speed", SignalKind::HorizontalSpeed, Dim::speed(), false, Shape::OneDrone},
      {"acceleration", SignalKind::Acceleration, Dim::acceleration(), false, Shape::OneDrone},
      {"tilt", SignalKind::Tilt, Dim::angle(), false, Shape::OneDrone},
      {"yaw", SignalKind::Yaw, Dim::angle(), false, Shape::OneDrone},
      {"tracking_error", SignalKind::TrackingError, Dim::length(), false, Shape::OneDrone},
      {"estimator_error", SignalKind::EstimatorError, Dim::length(), false, Shape::OneDrone},
      {"battery", SignalKind::Battery, Dim::voltage(), false, Shape::OneDrone},
      {"touchdown_speed", SignalKind::TouchdownSpeed, Dim::speed(), false, Shape::OneDrone},
      {"latency", SignalKind::Latency, Dim::time(), false, Shape::OneDrone},
      {"loss", SignalKind::Loss, Dim::none(), false, Shape::OneDrone},
      {"distance", SignalKind::Distance, Dim::length(), false, Shape::Pair},
      {"distance_to", SignalKind::DistanceTo, Dim::length(), false, Shape::Point},
      {"clearance", SignalKind::Clearance, Dim::length(), false, Shape::OneDrone},
      {"log", SignalKind::Log, Dim::none(), false, Shape::Named},
      {"param", SignalKind::Param, Dim::none(), false, Shape::Named},
      {"separation", SignalKind::Separation, Dim::length(), false, Shape::Set},
      {"horizontal_separation", SignalKind::HorizontalSeparation, Dim::length(), false, Shape::Set},
      {"vertical_separation", SignalKind::VerticalSeparation, Dim::length(), false, Shape::Set},
      {"landed", SignalKind::Landed, Dim::none(), true, Shape::OneDrone},
      {"crashed", SignalKind::Crashed, Dim::none(), true, Shape::OneDrone},
      {"flying", SignalKind::Flying, Dim::none(), true, Shape::OneDrone},
      {"inside", SignalKind::Inside, Dim::none(), true, Shape::Box},
      {"outside", SignalKind::Outside, Dim::none(), true, Shape::Box},
  };
  return table;
}

const SignalInfo* find_signal(const std::string& name) {
  for (const auto& s : signal_table())
    if (name == s.name) return &s;
  return nullptr;
}

std::vector<std::string> signal_names() {
  std::vector<std::string> v;
  for (const auto& s : signal_table()) v.push_back(s.name);
  return v;
}

CompareOp flip(CompareOp op) {
  switch (op) {
    case CompareOp::Less:
      return CompareOp::Greater;
    case CompareOp::LessEqual:
      return CompareOp::GreaterEqual;
    case CompareOp::Greater:
      return CompareOp::Less;
    case CompareOp::GreaterEqual:
      return CompareOp::LessEqual;
  }
  return op;
}

bool is_signal_expr(const ast::Expr& e) {
  if (e.kind == ast::Expr::Kind::Aggregate) return true;
  return e.kind == ast::Expr::Kind::Call && e.items[0]->kind == ast::Expr::Kind::Name &&
         find_signal(e.items[0]->text);
}

bool has_temporal(const Formula& f) {
  using K = Formula::Kind;
  if (f.kind == K::Always || f.kind == K::Eventually || f.kind == K::Until || f.kind == K::Dwell)
    return true;
  if (f.kind == K::Compare && f.aggregate != Aggregate::None) return true;
  for (const auto& c : f.children)
    if (c && has_temporal(*c)) return true;
  return false;
}

// An aggregate taken over the window of the clause this formula is the body of.
bool aggregates_here(const Formula& f) {
  using K = Formula::Kind;
  if (f.kind == K::Compare) return f.aggregate != Aggregate::None;
  if (f.kind == K::Always || f.kind == K::Eventually || f.kind == K::Until || f.kind == K::Dwell)
    return false;
  for (const auto& c : f.children)
    if (c && aggregates_here(*c)) return true;
  return false;
}

std::string source_of(const SourceFile& file, const ast::Expr& e) {
  return file.text().substr(e.begin, e.end - e.begin);
}

// A command of the timeline, by the name the language gives it.
bool command_is(const Command& c, const std::string& name) {
  if (name == "takeoff") return std::holds_alternative<Takeoff>(c.body);
  if (name == "land") return std::holds_alternative<Land>(c.body);
  if (name == "go_to") return std::holds_alternative<GoTo>(c.body);
  if (name == "stop") return std::holds_alternative<Stop>(c.body);
  if (name == "hover") return std::holds_alternative<Hover>(c.body);
  if (name == "velocity") return std::holds_alternative<Velocity>(c.body);
  if (name == "follow") return std::holds_alternative<Follow>(c.body);
  if (name == "set") return std::holds_alternative<SetParam>(c.body);
  const Fault* f = std::get_if<Fault>(&c.body);
  if (!f) return false;
  if (name == "fault") return true;  // any fault
  if (name == "motor_fault") return f->kind == Fault::Kind::Motor;
  if (name == "kill") return f->kind == Fault::Kind::Kill;
  if (name == "battery") return f->kind == Fault::Kind::Battery;
  if (name == "radio_outage") return f->kind == Fault::Kind::RadioOutage;
  return false;
}

const std::vector<std::string>& command_words() {
  static const std::vector<std::string> words = {"takeoff", "land",     "go_to",   "stop",
                                                 "hover",   "velocity", "follow",  "set",
                                                 "fault",   "kill",     "battery", "radio_outage"};
  return words;
}

}  // namespace

std::optional<DroneSet> ExpectEvaluator::sorted_set(const Value& v, const std::string& what) {
  auto set = ex_.drones(v, what);
  if (!set) return std::nullopt;
  std::sort(set->begin(), set->end());
  set->erase(std::unique(set->begin(), set->end()), set->end());
  return set;
}

std::optional<DroneTerm> ExpectEvaluator::drone_term(const Value& v, Quantifier implicit,
                                                     Context& ctx, const std::string& what) {
  auto set = sorted_set(v, what);
  if (!set) return std::nullopt;
  DroneTerm t;
  if (set->size() == 1) {
    t.drone = (*set)[0];
    return t;
  }
  // The innermost quantifier over the same set binds it.
  for (auto it = ctx.bound.rbegin(); it != ctx.bound.rend(); ++it)
    if (it->first == *set) {
      t.variable = it->second;
      return t;
    }
  for (const Implicit& i : implicit_)
    if (i.set == *set && i.quantifier == implicit) {
      t.variable = i.variable;
      return t;
    }
  DroneVariable var;
  var.set = *set;
  var.written = v.str;
  variables_->push_back(var);
  t.variable = static_cast<int>(variables_->size()) - 1;
  implicit_.push_back({*set, implicit, t.variable});
  return t;
}

std::optional<Signal> ExpectEvaluator::signal(const ast::Expr& e, Aggregate* aggregate,
                                              Context& ctx) {
  const ast::Expr* call = &e;
  if (e.kind == ast::Expr::Kind::Aggregate) {
    call = e.items[0].get();
    *aggregate = e.text == "rms"   ? Aggregate::Rms
                 : e.text == "max" ? Aggregate::Max
                 : e.text == "min" ? Aggregate::Min
                                   : Aggregate::Mean;
  }
  if (call->kind != ast::Expr::Kind::Call || call->items[0]->kind != ast::Expr::Kind::Name ||
      !find_signal(call->items[0]->text)) {
    error(call->where, "expected a signal such as `altitude(cf1)`",
          "signals are " + list_names(signal_names(), 30));
    return std::nullopt;
  }
  const SignalInfo& info = *find_signal(call->items[0]->text);
  const std::string name = info.name;
  if (info.kind == SignalKind::Clearance && !state_.saw_clearance) {
    state_.saw_clearance = true;
    state_.clearance_where = call->items[0]->where;
    state_.clearance_file = diag_.file_ptr();
  }
  if (*aggregate != Aggregate::None && info.is_bool) {
    error(e.text_where, "`" + e.text + "` needs a numeric signal; `" + name + "` is true or false");
    return std::nullopt;
  }
  if (*aggregate != Aggregate::None && !ctx.aggregate_blocker.empty()) {
    error(e.text_where,
          "`" + e.text + "` is taken over an absolute window; " + ctx.aggregate_blocker +
              " is relative",
          "write the aggregate in a clause of its own with `during A .. B`");
    return std::nullopt;
  }
  Signal sig;
  sig.kind = info.kind;
  // Arguments: positional, but for `among:` of the separations.
  std::vector<const ast::Expr*> args;
  std::vector<bool> some;
  for (const auto& a : call->args) {
    if (!a.name.empty()) {
      if (a.name == "among" && info.shape == Shape::Set) {
        auto w = ex_.word(*a.value, "`among`");
        if (!w) return std::nullopt;
        if (*w != "flying") {
          error(a.value->where, "`among` takes `flying`",
                "write `" + name + "(cf, among: flying)`: the pairs of drones flying then");
          return std::nullopt;
        }
        sig.among_flying = true;
        continue;
      }
      error(a.name_where,
            info.shape == Shape::Set ? "`" + name + "` takes a set of drones and `among:`"
                                     : "signal arguments are not named",
            info.shape == Shape::Set
                ? "write `" + name + "(cf)` or `" + name + "(cf, among: flying)`"
                : "write `" + name + "(cf1)`");
      return std::nullopt;
    }
    const ast::Expr* arg = a.value.get();
    // `some(cf)` as the drones: for some drone of cf rather than for every drone.
    bool is_some = false;
    if (args.empty() && arg->kind == ast::Expr::Kind::Call &&
        arg->items[0]->kind == ast::Expr::Kind::Name && arg->items[0]->text == "some") {
      if (arg->args.size() != 1 || !arg->args[0].name.empty()) {
        error(arg->where, "`some` takes one set of drones", "write `some(cf)`");
        return std::nullopt;
      }
      if (info.shape == Shape::Set || info.shape == Shape::Pair) {
        error(arg->where, "`some` is for signals of one drone; `" + name + "` is over pairs",
              "write `some cf: ...` around the clause");
        return std::nullopt;
      }
      is_some = true;
      arg = arg->args[0].value.get();
    }
    args.push_back(arg);
    some.push_back(is_some);
  }
  auto arity = [&](std::size_t n, const std::string& example) {
    if (args.size() == n) return true;
    error(call->where,
          "`" + name + "` takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
              ", got " + std::to_string(args.size()),
          "write `" + example + "`");
    return false;
  };
  auto term = [&](std::size_t i) -> std::optional<DroneTerm> {
    Value v = ex_.eval(*args[i]);
    if (!v.ok()) return std::nullopt;
    if (v.str.empty()) v.str = source_of(diag_.file(), *args[i]);
    return drone_term(v, some[i] ? Quantifier::Some : Quantifier::All, ctx, "`" + name + "`");
  };
  switch (info.shape) {
    case Shape::OneDrone: {
      if (!arity(1, name + "(cf1)")) return std::nullopt;
      auto d = term(0);
      if (!d) return std::nullopt;
      sig.drone = *d;
      return sig;
    }
    case Shape::Pair: {
      if (!arity(2, "distance(cf1, cf2)")) return std::nullopt;
      auto a = term(0);
      auto b = term(1);
      if (!a || !b) return std::nullopt;
      if (a->variable < 0 && b->variable < 0 && a->drone == b->drone) {
        error(call->where, "`distance` needs two different drones",
              "write e.g. `distance(cf1, cf2)`");
        return std::nullopt;
      }
      auto contains = [&](const DroneTerm& set, const DroneTerm& one) {
        if (set.variable < 0 || one.variable >= 0) return false;
        const auto& s = (*variables_)[static_cast<std::size_t>(set.variable)].set;
        return std::find(s.begin(), s.end(), one.drone) != s.end();
      };
      if (contains(*a, *b) || contains(*b, *a) ||
          (a->variable >= 0 && a->variable == b->variable)) {
        error(call->where, "`distance` would measure a drone to itself",
              "leave it out of the set: `distance(cf - cf1, cf1)`");
        return std::nullopt;
      }
      sig.drone = *a;
      sig.other = *b;
      return sig;
    }
    case Shape::Point: {
      if (!arity(2, "distance_to(cf1, (0, 0, 1) m)")) return std::nullopt;
      auto a = term(0);
      Value p = ex_.eval(*args[1]);
      if (!a || !p.ok()) return std::nullopt;
      auto point = ex_.vector3(p, Dim::length(), "the point of `distance_to`");
      if (!point) return std::nullopt;
      sig.drone = *a;
      sig.point_m = *point;
      return sig;
    }
    case Shape::Named: {
      if (!arity(2, name + "(cf1, \"stateEstimate.z\")")) return std::nullopt;
      auto a = term(0);
      Value n = ex_.eval(*args[1]);
      if (!a || !n.ok()) return std::nullopt;
      auto text = ex_.text(n, "the firmware variable's name");
      if (!text) return std::nullopt;
      if (text->find('.') == std::string::npos || text->front() == '.' || text->back() == '.') {
        error(args[1]->where,
              "a firmware " + std::string(name == "log" ? "log variable" : "param") +
                  " is named `group.name`",
              name == "log" ? "write e.g. `log(cf1, \"stateEstimate.z\")`"
                            : "write e.g. `param(cf1, \"stabilizer.controller\")`");
        return std::nullopt;
      }
      sig.drone = *a;
      sig.name = *text;
      return sig;
    }
    case Shape::Box: {
      if (!arity(2, name + "(cf1, box(min: (-1, -1, 0) m, max: (1, 1, 2) m))")) return std::nullopt;
      auto a = term(0);
      if (!a) return std::nullopt;
      const Value b = ex_.eval(*args[1]);
      if (!b.ok()) return std::nullopt;
      if (b.kind != Value::Kind::Object || b.str != "box") {
        error(b.where, "`" + name + "` needs a `box(min: .., max: ..)`, got " + describe_value(b));
        return std::nullopt;
      }
      const auto box = ex_.box(b, "box(min: (-1, -1, 0) m, max: (1, 1, 2) m)");
      if (!box) return std::nullopt;
      sig.drone = *a;
      sig.box = *box;
      return sig;
    }
    case Shape::Set: {
      if (!arity(1, name + "(cf)")) return std::nullopt;
      Value v = ex_.eval(*args[0]);
      auto set = sorted_set(v, "`" + name + "`");
      if (!set) return std::nullopt;
      if (set->size() < 2) {
        error(args[0]->where, "`" + name + "` needs at least two drones",
              "write `" + name + "(all)` or a fleet");
        return std::nullopt;
      }
      sig.set = *set;
      return sig;
    }
  }
  return std::nullopt;
}

std::shared_ptr<Formula> ExpectEvaluator::comparison(const ast::Expr& e, Context& ctx) {
  using K = ast::Expr::Kind;
  const ast::Expr* sig_side = e.items[0].get();
  const ast::Expr* value_side = e.items[1].get();
  CompareOp op = e.op == Tok::Less        ? CompareOp::Less
                 : e.op == Tok::LessEqual ? CompareOp::LessEqual
                 : e.op == Tok::Greater   ? CompareOp::Greater
                                          : CompareOp::GreaterEqual;
  if (!is_signal_expr(*sig_side) && is_signal_expr(*value_side)) {
    std::swap(sig_side, value_side);
    op = flip(op);
  }
  if (!is_signal_expr(*sig_side)) {
    for (const ast::Expr* side : {sig_side, value_side}) {
      if (side->kind == K::Call && side->items[0]->kind == K::Name) {
        std::string near = closest_name(side->items[0]->text, signal_names());
        if (near.empty()) continue;
        error(side->items[0]->where, "unknown signal `" + side->items[0]->text + "`",
              "the closest known signal is `" + near + "`");
        return nullptr;
      }
    }
    error(e.where, "a comparison in `expect` needs a signal on one side",
          "signals are " + list_names(signal_names(), 30));
    return nullptr;
  }
  Aggregate agg = Aggregate::None;
  auto sig = signal(*sig_side, &agg, ctx);
  Value threshold = ex_.eval(*value_side);
  const ast::Expr* sig_call = sig_side->kind == K::Aggregate ? sig_side->items[0].get() : sig_side;
  std::string sname = sig_call->kind == K::Call && sig_call->items[0]->kind == K::Name
                          ? sig_call->items[0]->text
                          : "";
  const SignalInfo* info = find_signal(sname);
  // The threshold is checked even when the signal's drones are broken: its own error.
  if (!info || !threshold.ok()) return nullptr;
  const Dim dim = info->dim;
  if (!sig && (info->is_bool || threshold.kind != Value::Kind::Number || threshold.dim == dim))
    return nullptr;
  if (info->is_bool) {
    error(sig_side->where, "`" + sname + "` is true or false and cannot be compared",
          "use it alone: `expect " + sname + "(...)` or `expect not " + sname + "(...)`");
    return nullptr;
  }
  if (threshold.kind == Value::Kind::Number && threshold.dim != dim) {
    double shown = threshold.num;
    if (!threshold.unit_text.empty())
      if (auto u = find_unit(threshold.unit_text)) shown = threshold.num / u->to_si;
    if (info->kind == SignalKind::Log || info->kind == SignalKind::Param) {
      error(value_side->where,
            "`" + sname + "` is in the firmware's own units: compare it with a plain number",
            "write e.g. `" + sname + "(cf1, \"...\") <= " + format_quantity(shown, Dim::none()) +
                "`");
      return nullptr;
    }
    error(
        value_side->where,
        "`" + sname + "` is " + describe_dim(dim) + " and cannot be compared with " +
            describe_dim(threshold.dim),
        "write " + with_article(dim_kind(dim)) + " such as `" + example_quantity(dim, shown) + "`");
    return nullptr;
  }
  auto t = ex_.quantity(threshold, dim, "the threshold");
  if (!t || !sig) return nullptr;
  auto f = std::make_shared<Formula>();
  f->kind = Formula::Kind::Compare;
  f->signal = *sig;
  f->aggregate = agg;
  f->op = op;
  f->threshold = *t;
  f->unit = si_symbol(dim);
  f->where = e.where;
  if (agg != Aggregate::None) f->window = ctx.aggregate_window.value_or(Window{});
  return f;
}

std::shared_ptr<Formula> ExpectEvaluator::truth_signal(const ast::Expr& e, Context& ctx) {
  const SignalInfo& info = *find_signal(e.items[0]->text);
  if (!info.is_bool) {
    error(e.where, "`" + std::string(info.name) + "` is " + describe_dim(info.dim) + "; compare it",
          "write e.g. `" + std::string(info.name) + "(...) <= " + example_quantity(info.dim) + "`");
    return nullptr;
  }
  Aggregate agg = Aggregate::None;
  auto sig = signal(e, &agg, ctx);
  if (!sig) return nullptr;
  auto f = std::make_shared<Formula>();
  f->kind = Formula::Kind::Bool;
  f->signal = *sig;
  f->where = e.where;
  return f;
}

std::shared_ptr<Formula> ExpectEvaluator::quantified(const ast::Expr& e, Context& ctx) {
  const std::string& word = e.text;
  Value set_value = ex_.eval(*e.items[1]);
  if (!set_value.ok()) return nullptr;
  auto set = sorted_set(set_value, "`" + word + "`");
  if (!set) return nullptr;
  auto f = std::make_shared<Formula>();
  f->kind = Formula::Kind::Quantified;
  f->where = e.where;
  f->quantifier = word == "all"        ? Quantifier::All
                  : word == "some"     ? Quantifier::Some
                  : word == "at least" ? Quantifier::AtLeast
                                       : Quantifier::AtMost;
  const int n = static_cast<int>(set->size());
  const std::string written = source_of(diag_.file(), *e.items[1]);
  if (e.items[0]) {
    auto k = ex_.whole_number(ex_.eval(*e.items[0]), "the count of `" + word + "`");
    if (!k) return nullptr;
    const bool least = f->quantifier == Quantifier::AtLeast;
    const int lo = least ? 1 : 0, hi = least ? n : n - 1;
    if (*k < lo || *k > hi) {
      const std::string always = least ? (*k < lo ? "always true" : "never true")
                                       : (*k < lo ? "never true" : "always true");
      error(e.items[0]->where,
            "`" + word + " " + std::to_string(*k) + " of " + written + "` is " + always + ": `" +
                written + "` has " + std::to_string(n) + " drone" + (n == 1 ? "" : "s"),
            "the count is from " + std::to_string(lo) + " to " + std::to_string(hi));
      return nullptr;
    }
    f->count = *k;
  }
  DroneVariable var;
  var.set = *set;
  var.written = written;
  variables_->push_back(var);
  f->variable = static_cast<int>(variables_->size()) - 1;
  ctx.bound.emplace_back(*set, f->variable);
  // The shorthand `at most 1 of cf crashed`: a bare signal name is that signal of the set.
  const ast::Expr& body = *e.items[2];
  std::shared_ptr<Formula> child;
  if (body.kind == ast::Expr::Kind::Name && find_signal(body.text) &&
      find_signal(body.text)->shape == Shape::OneDrone && find_signal(body.text)->is_bool) {
    auto leaf = std::make_shared<Formula>();
    leaf->kind = Formula::Kind::Bool;
    leaf->signal.kind = find_signal(body.text)->kind;
    leaf->signal.drone.variable = f->variable;
    leaf->where = body.where;
    child = leaf;
  } else {
    child = formula(body, ctx);
  }
  ctx.bound.pop_back();
  if (!child) return nullptr;
  f->children = {child};
  return f;
}

bool ExpectEvaluator::window(const ast::WindowSyntax& w, Context& ctx, Formula& op) {
  Window win;  // the whole run
  const std::string& word = w.word;
  if (word.empty()) {
    op.window = win;
    return true;
  }
  auto check_time = [&](SimTime t, SourceRange where, const std::string& what) {
    state_.time_checks.push_back({t, where, diag_.file_ptr(), what});
  };
  if (word == "during") {
    Value v = ex_.eval(*w.value);
    if (!v.ok()) return false;
    if (v.kind != Value::Kind::Range) {
      // `during 2 s - 10 s`: a range is written with `..`.
      const ast::Expr& wv = *w.value;
      std::string help = "write `during 5 s .. 9 s`";
      if (wv.kind == ast::Expr::Kind::Binary && wv.op == Tok::Minus && wv.items.size() == 2)
        help = "a range is written with `..`: `during " + source_of(diag_.file(), *wv.items[0]) +
               " .. " + source_of(diag_.file(), *wv.items[1]) + "`";
      error(w.value->where, "`during` needs a time range, got " + describe_value(v), help);
      return false;
    }
    if (v.items.size() == 3) {
      error(w.value->where, "a window takes no `step`", "write `during 5 s .. 9 s`");
      return false;
    }
    auto a = ex_.time_value(v.items[0], "the start of `during`");
    auto b = ex_.time_value(v.items[1], "the end of `during`");
    if (!a || !b) return false;
    if (*b == *a) {
      error(w.value->where, "the window is empty: it ends where it starts",
            "for one instant write `at " + format_quantity(time_to_seconds(*a), Dim::time()) + "`");
      return false;
    }
    if (*b < *a) {
      error(w.value->where, "the window ends before it starts",
            "write the earlier time first: `during " +
                format_quantity(time_to_seconds(*b), Dim::time()) + " .. " +
                format_quantity(time_to_seconds(*a), Dim::time()) + "`");
      return false;
    }
    if (*a < 0) {
      error(w.value->where, "a window starts at 0 s or later", "write e.g. `during 0 s .. 5 s`");
      return false;
    }
    win.from = *a;
    win.to = *b;
    win.to_end = false;
    check_time(*b, w.value->where, "the end of the window");
  } else if (word == "from" || word == "by" || word == "at") {
    auto t = ex_.time_value(ex_.eval(*w.value), "`" + word + "`");
    if (!t) return false;
    if (*t < 0) {
      error(w.value->where, "`" + word + "` needs a time of 0 s or later",
            "times count from the start of the run");
      return false;
    }
    if (word == "from") {
      win.from = *t;
      check_time(*t, w.value->where, "the start of the window");
    } else if (word == "by") {
      win.to = *t;
      win.to_end = false;
      check_time(*t, w.value->where,
                 "`by " + format_quantity(time_to_seconds(*t), Dim::time()) + "`");
    } else {
      win.from = win.to = *t;
      win.to_end = false;
      check_time(*t, w.value->where, "`at`");
    }
  } else {  // within D [after E], after E
    if (word == "within") {
      auto d = ex_.time_value(ex_.eval(*w.value), "`within`");
      if (!d) return false;
      if (*d <= 0) {
        error(w.value->where, "`within` needs a duration above 0 s", "write e.g. `within 3 s`");
        return false;
      }
      win.base = Window::Base::Relative;
      win.to = *d;
      win.to_end = false;
    } else {
      win.base = Window::Base::Relative;  // replaced by the anchor below
    }
    if (w.event) {
      win.base = Window::Base::Anchored;
      const ast::Expr& ev = *w.event;
      // A command or fault of the timeline: `cf1.land`, `cf1.land()`, `fault(cf2)`.
      const ast::Expr* member = &ev;
      if (ev.kind == ast::Expr::Kind::Call && ev.items[0]->kind == ast::Expr::Kind::Member &&
          ev.args.empty())
        member = ev.items[0].get();
      std::string command;
      const ast::Expr* who = nullptr;
      if (member->kind == ast::Expr::Kind::Member) {
        command = member->text;
        who = member->items[0].get();
        if (std::find(command_words().begin(), command_words().end(), command) ==
            command_words().end()) {
          std::string near = closest_name(command, command_words());
          error(member->text_where, "`" + command + "` is not a command an event can name",
                near.empty() ? "commands are " + list_names(command_words(), 20)
                             : "the closest command is `" + near + "`");
          return false;
        }
      } else if (ev.kind == ast::Expr::Kind::Call && ev.items[0]->kind == ast::Expr::Kind::Name &&
                 ev.items[0]->text == "fault") {
        if (ev.args.size() != 1 || !ev.args[0].name.empty()) {
          error(ev.where, "`fault` takes the drone", "write `after fault(cf2)`");
          return false;
        }
        command = "fault";
        who = ev.args[0].value.get();
      }
      if (who) {
        auto set = sorted_set(ex_.eval(*who), "the event");
        if (!set) return false;
        PendingAnchor p{&op,        *set,     command,          win.from, win.to,
                        win.to_end, ev.where, diag_.file_ptr(), 0};
        pending_here_.push_back(p);
        win.base = Window::Base::Absolute;  // until finish() gives it the command's time
      } else {
        Context event_ctx = ctx;
        event_ctx.in_event = true;
        auto anchor = formula(ev, event_ctx);
        if (!anchor) return false;
        if (has_temporal(*anchor)) {
          error(ev.where, "an event is an instant: it has no window or aggregate",
                "name a command (`cf1.land`), a fault (`fault(cf2)`) or a state (`crashed(cf3)`)");
          return false;
        }
        op.anchor = anchor;
      }
    }
  }
  op.window = win;
  return true;
}

std::shared_ptr<Formula> ExpectEvaluator::group(const ast::Expr& g, Context& ctx, bool top) {
  const ast::WindowSyntax& w = *g.window;
  if (ctx.in_event && (!g.text.empty() || !w.word.empty() || w.dwell)) {
    error(g.where, "an event is an instant: it has no window",
          "name a command (`cf1.land`), a fault (`fault(cf2)`) or a state (`crashed(cf3)`)");
    return nullptr;
  }
  const ast::Expr& body = *g.items[0];
  const bool body_until =
      body.kind == ast::Expr::Kind::Binary && body.op == Tok::Ident && body.text == "until";
  auto op = std::make_shared<Formula>();
  op->where = g.where;
  if (w.dwell) {
    op->kind = Formula::Kind::Dwell;
    if (!g.text.empty()) {
      error(g.text_where, "`" + g.text + "` does not go with `for at least`",
            "`P for at least D` already means: some stretch of D where P holds throughout");
      return nullptr;
    }
    auto d = ex_.time_value(ex_.eval(*w.dwell), "`for at least`");
    if (!d) return nullptr;
    if (*d <= 0) {
      error(w.dwell->where, "`for at least` needs a duration above 0 s",
            "write e.g. `for at least 2 s`");
      return nullptr;
    }
    op->dwell = *d;
  } else if (g.text == "eventually") {
    op->kind = Formula::Kind::Eventually;
  } else if (g.text == "always") {
    op->kind = Formula::Kind::Always;
  } else if (body_until) {
    op->kind = Formula::Kind::Until;
  } else if (w.word == "within") {
    op->kind = Formula::Kind::Eventually;
  } else {
    op->kind = Formula::Kind::Always;
  }
  if (body_until && op->kind != Formula::Kind::Until) {
    error(body.text_where, "`until` takes the window of its clause",
          "put `" + source_of(diag_.file(), body) + "` in parentheses");
    return nullptr;
  }
  if (!window(w, ctx, *op)) return nullptr;
  if (w.word.empty() && !top && op->kind != Formula::Kind::Dwell) {
    // A nested clause without a window looks ahead from where it is judged.
    op->window.base = Window::Base::Relative;
  }
  if (op->kind == Formula::Kind::Dwell && !op->window.to_end &&
      op->window.base != Window::Base::Anchored && op->window.to - op->window.from < op->dwell &&
      pending_here_.empty()) {
    error(w.dwell->where, "the window is shorter than the stretch it must hold for",
          "lengthen the window or shorten `for at least`");
    return nullptr;
  }
  // An aggregate below is taken over this window when it is absolute.
  Context inner = ctx;
  const bool absolute = op->window.base == Window::Base::Absolute && !op->anchor &&
                        (pending_here_.empty() || pending_here_.back().node != op.get());
  if (absolute) {
    inner.aggregate_window = op->window;
    inner.aggregate_blocker.clear();
  } else {
    inner.aggregate_blocker = w.word.empty() ? "a clause without a window" : "`" + w.word + "`";
  }
  if (body_until) {
    auto a = formula(*body.items[0], inner);
    auto b = formula(*body.items[1], inner);
    if (!a || !b) return nullptr;
    op->children = {a, b};
  } else {
    auto child = formula(body, inner);
    if (!child) return nullptr;
    op->children = {child};
  }
  if (absolute && aggregates_here(*op->children[0])) {
    if (op->kind == Formula::Kind::Eventually) {
      error(g.text_where.line ? g.text_where : g.where,
            "`eventually` does not apply to an aggregate",
            "an aggregate is one number over the whole window; remove `eventually`");
      return nullptr;
    }
    if (w.word == "at") {
      error(w.where, "an aggregate needs a window longer than an instant", "write `during A .. B`");
      return nullptr;
    }
  }
  return op;
}

namespace {

// `a and b and c`, `a or b or c`: the chains of a formula (`implies` and `until` do not chain).
bool is_formula_chain_link(const ast::Expr& e) {
  return e.kind == ast::Expr::Kind::Binary && e.op == Tok::Ident &&
         (e.text == "and" || e.text == "or");
}

}  // namespace

// A chain of `and`s is folded in a loop from its innermost link out, as ExprEvaluator::eval
// folds `1 + 1 + ...`: the recursion follows the nesting of the formula, not its length.
std::shared_ptr<Formula> ExpectEvaluator::formula(const ast::Expr& e, Context& ctx) {
  Diagnostics::Depth depth(diag_);
  if (!depth.ok(e.where)) return nullptr;
  std::vector<const ast::Expr*> links;  // outermost first
  const ast::Expr* n = &e;
  std::shared_ptr<Formula> f;
  while (true) {
    if (!diag_.step(n->where)) break;
    if (!is_formula_chain_link(*n)) {
      f = formula_leaf(*n, ctx);
      break;
    }
    links.push_back(n);
    n = n->items[0].get();
  }
  for (auto link = links.rbegin(); link != links.rend(); ++link) {
    const ast::Expr& l = **link;
    auto b = formula(*l.items[1], ctx);
    if (!f || !b) {
      f = nullptr;
      continue;
    }
    auto both = std::make_shared<Formula>();
    both->where = l.where;
    both->kind = l.text == "and" ? Formula::Kind::And : Formula::Kind::Or;
    both->children = {f, b};
    f = both;
  }
  return f;
}

std::shared_ptr<Formula> ExpectEvaluator::formula_leaf(const ast::Expr& e, Context& ctx) {
  using K = ast::Expr::Kind;
  if (e.kind == K::Paren) return formula(*e.items[0], ctx);
  if (e.kind == K::Group) return group(e, ctx, false);
  if (e.kind == K::Quantifier) return quantified(e, ctx);
  auto f = std::make_shared<Formula>();
  f->where = e.where;
  if (e.kind == K::Unary && e.op == Tok::Ident) {  // not
    auto child = formula(*e.items[0], ctx);
    if (!child) return nullptr;
    f->kind = Formula::Kind::Not;
    f->children = {child};
    return f;
  }
  if (e.kind == K::Binary && e.op == Tok::Ident) {  // and, or, implies, until
    if (e.text == "until") {
      // `P until Q` inside a clause: the clause is that until, over the rest of the run.
      auto a = formula(*e.items[0], ctx);
      auto b = formula(*e.items[1], ctx);
      if (!a || !b) return nullptr;
      f->kind = Formula::Kind::Until;
      f->window.base = Window::Base::Relative;
      f->children = {a, b};
      return f;
    }
    auto a = formula(*e.items[0], ctx);  // implies (and, or: formula() folds them)
    auto b = formula(*e.items[1], ctx);
    if (!a || !b) return nullptr;
    f->kind = Formula::Kind::Implies;
    f->children = {a, b};
    return f;
  }
  if (e.kind == K::Binary && (e.op == Tok::Less || e.op == Tok::LessEqual || e.op == Tok::Greater ||
                              e.op == Tok::GreaterEqual))
    return comparison(e, ctx);
  if (e.kind == K::Binary && (e.op == Tok::Equal || e.op == Tok::NotEqual)) {
    const ast::Expr* l = e.items[0].get();
    const ast::Expr* r = e.items[1].get();
    const bool named = [&] {
      for (const ast::Expr* side : {l, r})
        if (side->kind == K::Call && side->items[0]->kind == K::Name &&
            (side->items[0]->text == "param" || side->items[0]->text == "log"))
          return true;
      return false;
    }();
    if (named && e.op == Tok::Equal) {
      // `param(cf1, "stabilizer.controller") == 6`: a firmware integer, exactly: both bounds.
      const ast::Expr* sig = is_signal_expr(*l) ? l : r;
      const ast::Expr* val = sig == l ? r : l;
      Aggregate agg = Aggregate::None;
      auto s = signal(*sig, &agg, ctx);
      auto v = ex_.quantity(ex_.eval(*val), Dim::none(), "the value");
      if (!s || !v) return nullptr;
      auto ge = std::make_shared<Formula>();
      ge->kind = Formula::Kind::Compare;
      ge->signal = *s;
      ge->op = CompareOp::GreaterEqual;
      ge->threshold = *v;
      ge->where = e.where;
      auto le = std::make_shared<Formula>(*ge);
      le->op = CompareOp::LessEqual;
      f->kind = Formula::Kind::And;
      f->children = {ge, le};
      return f;
    }
    error(e.text_where.line ? e.text_where : e.where,
          named ? "`!=` is `not (... == ...)`" : "`expect` compares with `<`, `<=`, `>` or `>=`",
          named ? "write `not (" + source_of(diag_.file(), *l) +
                      " == " + source_of(diag_.file(), *r) + ")`"
                : "a measured signal is never exactly equal; bound it from both sides with `and` "
                  "(`==` is for firmware variables: `param(cf1, \"stabilizer.controller\") == 1`)");
    return nullptr;
  }
  if (e.kind == K::Call && is_signal_expr(e)) return truth_signal(e, ctx);
  if (e.kind == K::Aggregate) {
    error(e.where, "an aggregate needs a comparison",
          "write e.g. `rms tracking_error(cf) <= 0.05 m`");
    return nullptr;
  }
  if (e.kind == K::Call && e.items[0]->kind == K::Name) {
    std::string near = closest_name(e.items[0]->text, signal_names());
    error(e.items[0]->where, "unknown signal `" + e.items[0]->text + "`",
          near.empty() ? "signals are " + list_names(signal_names(), 30)
                       : "the closest known signal is `" + near + "`");
    return nullptr;
  }
  if (e.kind == K::Name && find_signal(e.text)) {
    error(e.where, "`" + e.text + "` needs its drones", "write `" + e.text + "(cf1)`");
    return nullptr;
  }
  Value v = ex_.eval(e);
  if (!v.ok()) return nullptr;
  error(e.where, "`expect` needs a condition on signals, got " + describe_value(v),
        "write e.g. `expect altitude(cf1) <= 2 m`");
  return nullptr;
}

void ExpectEvaluator::exec_expect(const ast::Stmt& s) {
  Expectation x;
  // The text as reports show it: the formula with its temporal keyword and its window.
  x.text = s.predicate_text;
  x.where = s.predicate->items[0]->where;
  x.must_fail = s.fails;
  bool ok = true;
  if (!s.name.empty()) {
    x.name = s.name;
  } else {
    std::string base = "line" + std::to_string(s.where.line);
    if (diag_.file_ptr() != main_) base = diag_.file().name() + ":" + base;
    int& n = state_.expectation_lines[base];
    ++n;
    x.name = n == 1 ? base : base + "." + std::to_string(n);
  }
  for (const auto& other : state_.scenario->expectations) {
    if (other.name == x.name && !s.name.empty()) {
      error(s.name_where,
            "an expectation named `" + x.name + "` already exists (line " +
                std::to_string(other.where.line) + ")",
            "give each expectation its own name");
      ok = false;
    }
  }
  variables_ = &x.variables;
  implicit_.clear();
  pending_here_.clear();
  Context ctx;
  auto body = group(*s.predicate, ctx, true);
  if (!body) ok = false;
  if (body) {
    // The sets no quantifier binds, around the whole formula, the first written outermost.
    std::shared_ptr<Formula> root = body;
    for (auto it = implicit_.rbegin(); it != implicit_.rend(); ++it) {
      auto q = std::make_shared<Formula>();
      q->kind = Formula::Kind::Quantified;
      q->quantifier = it->quantifier;
      q->variable = it->variable;
      q->where = body->where;
      q->children = {root};
      root = q;
    }
    x.formula = root;
  }
  variables_ = nullptr;
  if (s.seed_share) {
    auto share = ex_.quantity(ex_.eval(*s.seed_share), Dim::none(), "the share of seeds");
    if (!share) {
      ok = false;
    } else if (*share <= 0 || *share > 1) {
      error(s.seed_share->where, "the share of seeds must be above 0 % and at most 100 %",
            "write e.g. `in 95 % of seeds`");
      ok = false;
    } else {
      x.seed_share = *share;
      state_.saw_seed_share = true;
      state_.seed_share_where = s.seed_share_where;
      state_.seed_share_file = diag_.file_ptr();
    }
  }
  if (ok) {
    for (PendingAnchor& p : pending_here_) {
      p.expectation = state_.scenario->expectations.size();
      pending_.push_back(p);
    }
    state_.scenario->expectations.push_back(std::move(x));
  }
  pending_here_.clear();
}

void ExpectEvaluator::finish() {
  const auto& timeline = state_.scenario->timeline;
  for (const PendingAnchor& p : pending_) {
    const Command* first = nullptr;
    for (const Command& c : timeline) {
      if (!command_is(c, p.command)) continue;
      const bool targets = std::any_of(c.targets.begin(), c.targets.end(), [&](int d) {
        return std::binary_search(p.drones.begin(), p.drones.end(), d);
      });
      if (!targets) continue;
      if (!first || c.time < first->time) first = &c;
    }
    if (!first) {
      diag_.set_file(p.file);
      error(p.where, "no `" + p.command + "` command of these drones is on the timeline",
            "the window starts at that command: add it (`at 10 s: ...`), or name another event");
      continue;
    }
    p.node->window.base = Window::Base::Absolute;
    p.node->window.from = first->time + p.from;
    p.node->window.to = first->time + p.to;
    p.node->window.to_end = p.to_end;
  }
  pending_.clear();
}

}  // namespace crazysim::dsl
