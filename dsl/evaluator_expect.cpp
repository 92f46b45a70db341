// Expectations: a predicate over signals, a temporal form and a window in time.
#include "dsl/evaluator_expect.h"

#include <algorithm>

#include "dsl/call_args.h"
#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

struct SignalInfo {
  const char* name;
  SignalKind kind;
  Dim dim;
  bool is_bool;
};

const std::vector<SignalInfo>& signal_table() {
  static const std::vector<SignalInfo> table = {
      {"altitude", SignalKind::Altitude, Dim::length(), false},
      {"separation", SignalKind::Separation, Dim::length(), false},
      {"distance", SignalKind::Distance, Dim::length(), false},
      {"speed", SignalKind::Speed, Dim::speed(), false},
      {"tilt", SignalKind::Tilt, Dim::angle(), false},
      {"tracking_error", SignalKind::TrackingError, Dim::length(), false},
      {"battery", SignalKind::Battery, Dim::voltage(), false},
      {"landed", SignalKind::Landed, Dim::none(), true},
      {"crashed", SignalKind::Crashed, Dim::none(), true},
      {"flying", SignalKind::Flying, Dim::none(), true},
      {"inside", SignalKind::Inside, Dim::none(), true},
      {"outside", SignalKind::Outside, Dim::none(), true},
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

}  // namespace

std::optional<Signal> ExpectEvaluator::signal(const ast::Expr& e, Aggregate* aggregate, Dim* dim) {
  const ast::Expr* call = &e;
  if (e.kind == ast::Expr::Kind::Aggregate) {
    call = e.items[0].get();
    *aggregate = e.text == "rms"   ? Aggregate::Rms
                 : e.text == "max" ? Aggregate::Max
                                   : Aggregate::Mean;
  }
  if (call->kind != ast::Expr::Kind::Call || call->items[0]->kind != ast::Expr::Kind::Name ||
      !find_signal(call->items[0]->text)) {
    error(call->where, "expected a signal such as `altitude(cf1)`",
          "signals are " + list_names(signal_names(), 20));
    return std::nullopt;
  }
  const SignalInfo& info = *find_signal(call->items[0]->text);
  if (*aggregate != Aggregate::None && info.is_bool) {
    error(e.text_where,
          "`" + e.text + "` needs a numeric signal; `" + info.name + "` is true or false");
    return std::nullopt;
  }
  *dim = info.dim;
  Signal sig;
  sig.kind = info.kind;
  std::vector<Value> args;
  for (const auto& a : call->args) {
    if (!a.name.empty()) {
      error(a.name_where, "signal arguments are not named",
            "write `" + std::string(info.name) + "(cf1)`");
      return std::nullopt;
    }
    // `some(cf)` as the drones: for some drone of cf rather than for every drone.
    const ast::Expr* arg = a.value.get();
    if (args.empty() && arg->kind == ast::Expr::Kind::Call &&
        arg->items[0]->kind == ast::Expr::Kind::Name && arg->items[0]->text == "some") {
      if (arg->args.size() != 1 || !arg->args[0].name.empty()) {
        error(arg->where, "`some` takes one set of drones", "write `some(cf)`");
        return std::nullopt;
      }
      if (info.kind == SignalKind::Separation || info.kind == SignalKind::Distance) {
        error(arg->where,
              "`some` is for signals of one drone; `" + std::string(info.name) + "` is over pairs");
        return std::nullopt;
      }
      sig.quantifier = Quantifier::Some;
      arg = arg->args[0].value.get();
    }
    Value v = ex_.eval(*arg);
    if (!v.ok()) return std::nullopt;
    args.push_back(std::move(v));
  }
  std::string name = info.name;
  auto arity = [&](std::size_t n, const std::string& example) {
    if (args.size() == n) return true;
    error(call->where,
          "`" + name + "` takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
              ", got " + std::to_string(args.size()),
          "write `" + example + "`");
    return false;
  };
  if (info.kind == SignalKind::Distance) {
    if (!arity(2, "distance(cf1, cf2)")) return std::nullopt;
    auto a = ex_.drones(args[0], "`distance`");
    auto b = ex_.drones(args[1], "`distance`");
    if (!a || !b) return std::nullopt;
    if (a->size() != 1 || b->size() != 1) {
      error(call->where, "`distance` is between two single drones",
            "use `separation(cf)` for a fleet");
      return std::nullopt;
    }
    if ((*a)[0] == (*b)[0]) {
      error(call->where, "`distance` needs two different drones",
            "write e.g. `distance(cf1, cf2)`");
      return std::nullopt;
    }
    sig.drones = *a;
    sig.others = *b;
    return sig;
  }
  if (info.kind == SignalKind::Inside || info.kind == SignalKind::Outside) {
    if (!arity(2, name + "(cf1, box(min: (-1, -1, 0) m, max: (1, 1, 2) m))")) return std::nullopt;
    auto a = ex_.drones(args[0], "`" + name + "`");
    if (!a) return std::nullopt;
    const Value& b = args[1];
    if (b.kind != Value::Kind::Object || b.str != "box") {
      error(b.where, "`" + name + "` needs a `box(min: .., max: ..)`, got " + describe_value(b));
      return std::nullopt;
    }
    CallArgs box(diag_, "box", b.fields, b.where);
    const Value* lo = box.require("min", "(-1, -1, 0) m");
    const Value* hi = box.require("max", "(1, 1, 2) m");
    box.finish();
    auto l = lo ? ex_.vector3(*lo, Dim::length(), "`min`") : std::nullopt;
    auto h = hi ? ex_.vector3(*hi, Dim::length(), "`max`") : std::nullopt;
    if (!l || !h) return std::nullopt;
    if (l->x >= h->x || l->y >= h->y || l->z >= h->z) {
      error(b.where, "a box needs `min` below `max` on every axis",
            "write e.g. `box(min: (-1, -1, 0) m, max: (1, 1, 2) m)`");
      return std::nullopt;
    }
    sig.drones = *a;
    sig.box = Box{*l, *h};
    return sig;
  }
  if (!arity(1, name + "(cf1)")) return std::nullopt;
  auto a = ex_.drones(args[0], "`" + name + "`");
  if (!a) return std::nullopt;
  if (info.kind == SignalKind::Separation && a->size() < 2) {
    error(args[0].where, "`separation` needs at least two drones",
          "write `separation(all)` or a fleet");
    return std::nullopt;
  }
  sig.drones = *a;
  return sig;
}

PredicatePtr ExpectEvaluator::predicate(const ast::Expr& e) {
  using K = ast::Expr::Kind;
  if (!diag_.step(e.where)) return nullptr;
  auto p = std::make_shared<Predicate>();
  if (e.kind == K::Paren) return predicate(*e.items[0]);
  if (e.kind == K::Unary && e.op == Tok::Ident) {  // not
    auto child = predicate(*e.items[0]);
    if (!child) return nullptr;
    p->kind = Predicate::Kind::Not;
    p->children = {child};
    return p;
  }
  if (e.kind == K::Binary && e.op == Tok::Ident) {  // and, or, implies
    auto a = predicate(*e.items[0]);
    auto b = predicate(*e.items[1]);
    if (!a || !b) return nullptr;
    p->kind = e.text == "and"  ? Predicate::Kind::And
              : e.text == "or" ? Predicate::Kind::Or
                               : Predicate::Kind::Implies;
    p->children = {a, b};
    return p;
  }
  if (e.kind == K::Binary && (e.op == Tok::Less || e.op == Tok::LessEqual || e.op == Tok::Greater ||
                              e.op == Tok::GreaterEqual)) {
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
            "signals are " + list_names(signal_names(), 20));
      return nullptr;
    }
    Aggregate agg = Aggregate::None;
    Dim dim;
    auto sig = signal(*sig_side, &agg, &dim);
    Value threshold = ex_.eval(*value_side);
    const ast::Expr* sig_call =
        sig_side->kind == K::Aggregate ? sig_side->items[0].get() : sig_side;
    std::string sname = sig_call->kind == K::Call && sig_call->items[0]->kind == K::Name
                            ? sig_call->items[0]->text
                            : "";
    const SignalInfo* info = find_signal(sname);
    // The threshold is checked even when the signal's drones are broken: its own error.
    if (!info || !threshold.ok()) return nullptr;
    dim = info->dim;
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
      error(value_side->where,
            "`" + sname + "` is " + describe_dim(dim) + " and cannot be compared with " +
                describe_dim(threshold.dim),
            "write " + with_article(dim_kind(dim)) + " such as `" + example_quantity(dim, shown) +
                "`");
      return nullptr;
    }
    auto t = ex_.quantity(threshold, dim, "the threshold");
    if (!t || !sig) return nullptr;
    if (agg != Aggregate::None) aggregate_seen_ = true;
    p->kind = Predicate::Kind::Compare;
    p->signal = *sig;
    p->aggregate = agg;
    p->op = op;
    p->threshold = *t;
    p->unit = si_symbol(dim);
    return p;
  }
  if (e.kind == K::Binary && (e.op == Tok::Equal || e.op == Tok::NotEqual)) {
    error(e.text_where.line ? e.text_where : e.where,
          "`expect` compares with `<`, `<=`, `>` or `>=`",
          "a measured signal is never exactly equal; bound it from both sides with `and`");
    return nullptr;
  }
  if (e.kind == K::Call && is_signal_expr(e)) {
    Aggregate agg = Aggregate::None;
    Dim dim;
    const SignalInfo& info = *find_signal(e.items[0]->text);
    if (!info.is_bool) {
      error(
          e.where, "`" + std::string(info.name) + "` is " + describe_dim(info.dim) + "; compare it",
          "write e.g. `" + std::string(info.name) + "(...) <= " + example_quantity(info.dim) + "`");
      return nullptr;
    }
    auto sig = signal(e, &agg, &dim);
    if (!sig) return nullptr;
    p->kind = Predicate::Kind::Bool;
    p->signal = *sig;
    return p;
  }
  if (e.kind == K::Aggregate) {
    error(e.where, "an aggregate needs a comparison",
          "write e.g. `rms tracking_error(cf) <= 0.05 m`");
    return nullptr;
  }
  if (e.kind == K::Call && e.items[0]->kind == K::Name) {
    std::string near = closest_name(e.items[0]->text, signal_names());
    error(e.items[0]->where, "unknown signal `" + e.items[0]->text + "`",
          near.empty() ? "signals are " + list_names(signal_names(), 20)
                       : "the closest known signal is `" + near + "`");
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
  // The text as reports show it: the predicate with its temporal form and its window.
  x.text = s.predicate_text;
  if (!s.temporal.empty()) x.text = s.temporal + " " + x.text;
  if (!s.window.empty() && s.window_value) {
    const ast::Expr& w = *s.window_value;
    x.text += " " + s.window + " " + diag_.file().text().substr(w.begin, w.end - w.begin);
  }
  x.where = s.predicate->where;
  x.temporal = s.temporal == "eventually" ? Temporal::Eventually : Temporal::Always;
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
  aggregate_seen_ = false;
  x.predicate = predicate(*s.predicate);
  if (!x.predicate) ok = false;
  if (x.predicate && aggregate_seen_ && x.temporal == Temporal::Eventually) {
    error(s.temporal_where, "`eventually` does not apply to an aggregate",
          "an aggregate is one number over the whole window; remove `eventually`");
    ok = false;
  }
  if (x.predicate && aggregate_seen_ && s.window == "at") {
    error(s.window_where, "an aggregate needs a window longer than an instant",
          "write `during A .. B`");
    ok = false;
  }
  if (!s.window.empty()) {
    Value w = ex_.eval(*s.window_value);
    if (s.window == "during") {
      if (w.ok() && w.kind != Value::Kind::Range) {
        // `during 2 s - 10 s`: a range is written with `..`.
        const ast::Expr& wv = *s.window_value;
        std::string help = "write `during 5 s .. 9 s`";
        if (wv.kind == ast::Expr::Kind::Binary && wv.op == Tok::Minus && wv.items.size() == 2) {
          const std::string& text = diag_.file().text();
          const ast::Expr& a = *wv.items[0];
          const ast::Expr& b = *wv.items[1];
          help = "a range is written with `..`: `during " + text.substr(a.begin, a.end - a.begin) +
                 " .. " + text.substr(b.begin, b.end - b.begin) + "`";
        }
        error(s.window_value->where, "`during` needs a time range, got " + describe_value(w), help);
        ok = false;
      } else if (w.ok() && w.items.size() == 3) {
        error(s.window_value->where, "a window takes no `step`", "write `during 5 s .. 9 s`");
        ok = false;
      } else if (w.ok()) {
        auto a = ex_.time_value(w.items[0], "the start of `during`");
        auto b = ex_.time_value(w.items[1], "the end of `during`");
        if (!a || !b) {
          ok = false;
        } else if (*b == *a) {
          error(s.window_value->where, "the window is empty: it ends where it starts",
                "for one instant write `at " + format_quantity(time_to_seconds(*a), Dim::time()) +
                    "`");
          ok = false;
        } else if (*b < *a) {
          error(s.window_value->where, "the window ends before it starts",
                "write the earlier time first: `during " +
                    format_quantity(time_to_seconds(*b), Dim::time()) + " .. " +
                    format_quantity(time_to_seconds(*a), Dim::time()) + "`");
          ok = false;
        } else {
          x.from = *a;
          x.to = *b;
          state_.time_checks.push_back(
              {*b, s.window_value->where, diag_.file_ptr(), "the end of the window"});
        }
      } else {
        ok = false;
      }
    } else {
      auto t = ex_.time_value(w, "`" + s.window + "`");
      if (!t) {
        ok = false;
      } else if (s.window == "from") {
        x.from = *t;
        state_.time_checks.push_back(
            {*t, s.window_value->where, diag_.file_ptr(), "the start of the window"});
      } else if (s.window == "by") {
        x.from = 0;
        x.to = *t;
        state_.time_checks.push_back(
            {*t, s.window_value->where, diag_.file_ptr(),
             "`by " + format_quantity(time_to_seconds(*t), Dim::time()) + "`"});
      } else {  // at
        x.from = *t;
        x.to = *t;
        state_.time_checks.push_back({*t, s.window_value->where, diag_.file_ptr(), "`at`"});
      }
    }
  }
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
  if (ok) state_.scenario->expectations.push_back(std::move(x));
}

}  // namespace crazysim::dsl
