#include "dsl/evaluator_sweeps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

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

bool is_reserved_name(const std::string& name) {
  static const std::set<std::string> words = {
      "and", "or",     "not",   "implies", "during", "from",   "to",         "by",
      "at",  "in",     "of",    "fails",   "else",   "seeds",  "if",         "for",
      "let", "expect", "all",   "true",    "false",  "always", "eventually", "broadcast",
      "pi",  "drone",  "fleet", "import",  "sweep"};
  return words.count(name) > 0 || is_unit_name(name);
}

std::vector<Scopes::Binding> SweepPlan::bindings(std::size_t k, std::string* name) const {
  name->clear();
  if (broken) return fallback;
  std::vector<Scopes::Binding> out;
  std::size_t rest = k;
  // The last sweep varies fastest.
  std::vector<std::size_t> pick(sweeps.size());
  for (std::size_t i = sweeps.size(); i-- > 0;) {
    pick[i] = rest % sweeps[i].values.size();
    rest /= sweeps[i].values.size();
  }
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const Value& v = sweeps[i].values[pick[i]];
    out.push_back({sweeps[i].name, v});
    if (!name->empty()) *name += ",";
    *name += sweeps[i].name + "=" + variant_text(v);
  }
  return out;
}

SweepPlan collect_sweeps(const ast::File& file, Diagnostics& diag, Scopes& scopes,
                         ExprEvaluator& expr) {
  SweepPlan plan;
  auto error = [&](SourceRange where, const std::string& message, const std::string& help = "") {
    diag.error(where, message, help);
  };
  const Limits& limits = diag.limits();
  std::vector<Sweep>& sweeps = plan.sweeps;
  // When a sweep is broken the scenario runs once, unswept: each swept name is bound to
  // its first value, or to nothing (silently) when its values are the broken part.
  std::vector<std::string> fallback_names;
  auto fall_back = [&](const std::string& name, const Value& v) {
    // Later sweeps and `let`s cannot read a swept value yet: bound to nothing, they stay
    // quiet, and a sweep that needs one says so.
    scopes.bind(name, Value::invalid());
    if (std::find(fallback_names.begin(), fallback_names.end(), name) != fallback_names.end())
      return;
    fallback_names.push_back(name);
    plan.fallback.push_back({name, v});
  };
  for (const auto& s : file.statements) {
    if (s->kind != ast::Stmt::Kind::Setting) continue;
    if (s->keyword == "let") {
      // A sweep may read a `let` above it (`sweep latency in latencies`): evaluated here
      // on trial, its errors are reported when the variants run it for real.
      if (s->main && s->main->kind == ast::Expr::Kind::Name && s->assign && s->clauses.empty() &&
          !s->has_block) {
        Diagnostics::Muted muted(diag);
        scopes.bind(s->main->text, expr.eval(*s->assign));
      }
      continue;
    }
    if (s->keyword != "sweep") continue;
    if (!s->main || s->main->kind != ast::Expr::Kind::Name) {
      error(s->main ? s->main->where : s->where, "`sweep` needs a name to sweep",
            "write `sweep latency in [0 ms, 20 ms]` or `sweep seed in 1..10`");
      continue;
    }
    std::string name = s->main->text;
    const ast::Clause* in = nullptr;
    for (const auto& c : s->clauses)
      if (c.keyword == "in") in = &c;
    if (!in || s->clauses.size() != 1 || s->assign || s->has_block) {
      error(s->where, "`sweep` needs `in` and a list of values",
            "write `sweep " + s->main->text + " in [1, 2, 3]`");
      if (!is_reserved_name(name)) fall_back(name, Value::invalid());
      continue;
    }
    if (name != "seed" && is_reserved_name(name)) {
      error(s->main->where,
            "`" + name + "` is " + (is_unit_name(name) ? "a unit" : "reserved") +
                " and cannot be swept",
            "pick another name");
      continue;
    }
    bool duplicate = false;
    for (const auto& w : sweeps) duplicate = duplicate || w.name == name;
    if (duplicate) {
      error(s->main->where, "`" + name + "` is already swept", "merge the two value lists");
      continue;
    }
    long before = diag.reporter().attempts();
    Value list = expr.eval(*in->value);
    if (!list.ok()) {
      if (diag.reporter().attempts() == before)  // it read a `let` that could not be computed
        error(in->value->where,
              "the values of `sweep " + name + "` must be known before the variants run",
              "sweep a written list, or a `let` above the sweep that uses no other sweep "
              "and no drone");
      fall_back(name, Value::invalid());
      continue;
    }
    Sweep sw{name, {}};
    bool broken = false;
    if (list.kind == Value::Kind::Range && list.items.size() == 3) {
      auto values = expr.stepped_values(list, "a swept range", limits.max_variants);
      if (!values) broken = true;
      if (values) sw.values = std::move(*values);
    } else if (list.kind == Value::Kind::Range && !list.items[0].dim.dimensionless()) {
      error(list.where, "a swept range of " + describe_dim(list.items[0].dim) + " needs a step",
            "write e.g. `50 ms .. 100 ms step 10 ms`");
      broken = true;
    } else if (list.kind == Value::Kind::Range &&
               (list.items[0].num != std::floor(list.items[0].num) ||
                list.items[1].num != std::floor(list.items[1].num))) {
      error(list.where, "a swept range without `step` counts whole numbers",
            "give a step: write e.g. `0.5 .. 2.5 step 0.5`");
      broken = true;
    } else if (list.kind == Value::Kind::Range) {
      auto lo = expr.whole_number(list.items[0], "a swept range");
      auto hi = lo ? expr.whole_number(list.items[1], "a swept range") : std::nullopt;
      if (!lo || !hi) {
        broken = true;
      } else if (*hi < *lo || static_cast<long>(*hi) - *lo >= limits.max_variants) {
        error(list.where, "a swept range needs between 1 and " +
                              std::to_string(limits.max_variants) + " values");
        broken = true;
      } else {
        for (int i = *lo; i <= *hi; ++i)
          sw.values.push_back(Value::number(i, Dim::none(), list.where));
      }
    } else if (list.kind == Value::Kind::List && !list.items.empty()) {
      sw.values = list.items;
      for (const auto& v : sw.values) {
        if (v.kind != Value::Kind::Number && v.kind != Value::Kind::String &&
            v.kind != Value::Kind::Bool) {
          error(v.where,
                "a swept value is a number, a string or a truth value, got " + describe_value(v),
                "to sweep over lists, sweep an index and pick the item: `sweep i in 1..3`, "
                "then `lists[i]`");
          broken = true;
        }
      }
    } else {
      error(list.where, "`sweep` needs a non-empty list `[a, b]` or a range `1..10`, got " +
                            describe_value(list));
      broken = true;
    }
    if (broken) {
      fall_back(name, Value::invalid());
      continue;
    }
    if (name == "seed") {
      plan.seed_swept = true;
      for (const auto& v : sw.values) {
        auto n = expr.whole_number(v, "a seed");
        if (n && *n < 0)
          error(v.where, "a seed cannot be negative", "write e.g. `sweep seed in 1..20`");
      }
    }
    fall_back(name, sw.values.front());
    sweeps.push_back(std::move(sw));
  }
  if (diag.reporter().has_errors()) {
    // A broken sweep would multiply every later error: report the rest once, unswept.
    sweeps.clear();
    plan.broken = true;
  }
  std::size_t count = 1;
  for (const auto& sw : sweeps) {
    count *= sw.values.size();
    if (count > static_cast<std::size_t>(limits.max_variants)) {
      error(SourceRange{},
            "the sweeps make more than " + std::to_string(limits.max_variants) + " variants",
            "sweep fewer values");
      count = 0;
      break;
    }
  }
  plan.variant_count = count;
  return plan;
}

}  // namespace crazysim::dsl
