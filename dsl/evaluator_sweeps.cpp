#include "dsl/evaluator_sweeps.h"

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
  std::vector<Scopes::Binding> out;
  name->clear();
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

SweepPlan collect_sweeps(const ast::File& file, Diagnostics& diag, ExprEvaluator& expr) {
  SweepPlan plan;
  auto error = [&](SourceRange where, const std::string& message, const std::string& help = "") {
    diag.error(where, message, help);
  };
  const Limits& limits = diag.limits();
  std::vector<Sweep>& sweeps = plan.sweeps;
  for (const auto& s : file.statements) {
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
    if (name != "seed" && is_reserved_name(name)) {
      error(s->main->where, "`" + name + "` is reserved and cannot be swept", "pick another name");
      continue;
    }
    bool duplicate = false;
    for (const auto& w : sweeps) duplicate = duplicate || w.name == name;
    if (duplicate) {
      error(s->main->where, "`" + name + "` is already swept", "merge the two value lists");
      continue;
    }
    Value list = expr.eval(*in->value);
    if (!list.ok()) continue;
    Sweep sw{name, {}};
    if (list.kind == Value::Kind::Range) {
      auto lo = expr.whole_number(list.items[0], "a swept range");
      auto hi = expr.whole_number(list.items[1], "a swept range");
      if (!lo || !hi) continue;
      if (*hi < *lo || static_cast<long>(*hi) - *lo >= limits.max_variants) {
        error(list.where, "a swept range needs between 1 and " +
                              std::to_string(limits.max_variants) + " values");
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
      plan.seed_swept = true;
      for (const auto& v : sw.values) {
        auto n = expr.whole_number(v, "a seed");
        if (n && *n < 0) error(v.where, "a seed cannot be negative");
      }
    }
    sweeps.push_back(std::move(sw));
  }
  if (diag.reporter().has_errors()) {
    // A broken sweep would multiply every later error: report the rest once, unswept.
    sweeps.clear();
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
