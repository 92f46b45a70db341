// Expressions: names, arithmetic with dimensions, vectors, lists, ranges, math functions.
#include "dsl/evaluator_expr.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dsl/call_args.h"
#include "dsl/names.h"

namespace crazysim::dsl {

namespace {

bool is_number(const Value& v) { return v.kind == Value::Kind::Number; }

// `5 .. 6 s`: a unit written after the second end belongs to it alone; the help writes
// the range with the unit on both ends.
std::string range_units_help(const std::string& text, const ast::Expr& e, const Value& lo,
                             const Value& hi) {
  const ast::Expr& a = *e.items[0];
  const ast::Expr& b = *e.items[1];
  if (lo.dim.dimensionless() && a.kind == ast::Expr::Kind::Number && !a.unit &&
      b.kind == ast::Expr::Kind::Number && b.unit)
    return "a unit applies to one number only: write `" + text.substr(a.begin, a.end - a.begin) +
           " " + b.unit->text + " .. " + text.substr(b.begin, b.end - b.begin) + "`";
  if (hi.dim.dimensionless() && b.kind == ast::Expr::Kind::Number && !b.unit &&
      a.kind == ast::Expr::Kind::Number && a.unit)
    return "a unit applies to one number only: write `" + text.substr(a.begin, a.end - a.begin) +
           " .. " + text.substr(b.begin, b.end - b.begin) + " " + a.unit->text + "`";
  return "write both ends in " + describe_dim(lo.dim);
}

}  // namespace

std::vector<std::string> ExprEvaluator::known_names() const {
  std::vector<std::string> names = scopes_.names();
  for (const auto& d : state_.scenario->drones) names.push_back(d.name);
  for (const auto& f : state_.scenario->fleets) names.push_back(f.name);
  for (const char* n : {"all", "true", "false", "pi"}) names.push_back(n);
  return names;
}

namespace {

// A link of a left-leaning chain: its left operand (items[0]) is evaluated first.
bool is_chain_link(const ast::Expr& e) {
  using K = ast::Expr::Kind;
  return e.kind == K::Binary || e.kind == K::Index || e.kind == K::Member;
}

}  // namespace

// `1 + 1 + ... + 1`, `cf[1].position.x`: a chain is a tree as deep as the chain is long.
// Its left spine is walked in a loop and folded from the innermost link out, so the
// recursion (each a Depth) follows the nesting of the expression, never its length.
Value ExprEvaluator::eval(const ast::Expr& e) {
  Diagnostics::Depth depth(diag_);
  if (!depth.ok(e.where)) return Value::invalid(e.where);
  std::vector<const ast::Expr*> links;  // outermost first
  const ast::Expr* n = &e;
  Value v;
  while (true) {
    if (!diag_.step(n->where)) {
      v = Value::invalid(n->where);
      break;
    }
    if (!is_chain_link(*n)) {
      v = eval_leaf(*n);
      break;
    }
    links.push_back(n);
    n = n->items[0].get();
  }
  for (auto link = links.rbegin(); link != links.rend(); ++link) {
    const ast::Expr& l = **link;
    if (l.kind == ast::Expr::Kind::Binary)
      eval_binary(l, v);
    else if (l.kind == ast::Expr::Kind::Index)
      eval_index(l, v);
    else
      eval_member(l, v);
  }
  return v;
}

// Each kind in a function of its own, so that the frames on the path of a recursion (this
// dispatch, a parenthesis, an operator) hold only what that kind needs: the deepest nesting
// the parser accepts then fits any stack (docs/scenario-language.md, "Checking").
Value ExprEvaluator::eval_leaf(const ast::Expr& e) {
  using K = ast::Expr::Kind;
  switch (e.kind) {
    case K::Number:
    case K::String:
      return eval_literal(e);
    case K::Name:
      return eval_name(e);
    case K::Paren:
      return eval_paren(e);
    case K::Tuple:
      return eval_tuple(e);
    case K::List:
      return eval_list(e);
    case K::Group:
    case K::Quantifier:
    case K::Aggregate:
      return misplaced(e);
    case K::Unary:
      return eval_unary(e);
    case K::Binary:
    case K::Index:
    case K::Member:
      break;  // chain links: eval() folds them
    case K::Range:
      return eval_range(e);
    case K::Call:
      return eval_call(e);
    case K::From:
      return eval_from(e);
  }
  return Value::invalid(e.where);
}

Value ExprEvaluator::eval_literal(const ast::Expr& e) {
  Value v;
  if (e.kind == ast::Expr::Kind::String) {
    v.kind = Value::Kind::String;
    v.str = e.text;
    v.where = e.where;
    return v;
  }
  v = Value::number(e.number, Dim::none(), e.where);
  if (e.unit) {
    v.num = e.number * e.unit->to_si;
    v.dim = e.unit->dim;
    v.unit_text = e.unit->text;
  }
  return v;
}

Value ExprEvaluator::eval_paren(const ast::Expr& e) {
  Value v = eval(*e.items[0]);
  v.where = e.where;
  if (e.unit) v = apply_unit(std::move(v), *e.unit, e.where);
  return v;
}

Value ExprEvaluator::misplaced(const ast::Expr& e) {
  if (e.kind == ast::Expr::Kind::Aggregate) {
    error(e.text_where, "`" + e.text + "` aggregates a signal and belongs in an `expect`",
          "write e.g. `expect rms tracking_error(cf1) <= 0.05 m`");
    return Value::invalid(e.where);
  }
  error(e.where, "a time window or a quantifier belongs to an expectation's formula",
        "use it in `expect`");
  return Value::invalid(e.where);
}

Value ExprEvaluator::eval_tuple(const ast::Expr& e) {
  Value v;
  v.kind = Value::Kind::Tuple;
  v.where = e.where;
  for (const auto& item : e.items) {
    Value x = eval(*item);
    if (!x.ok()) return Value::invalid(e.where);
    if (!is_number(x)) {
      error(item->where, "a vector holds numbers, got " + describe_value(x));
      return Value::invalid(e.where);
    }
    v.items.push_back(std::move(x));
  }
  if (e.unit) v = apply_unit(std::move(v), *e.unit, e.where);
  return v;
}

Value ExprEvaluator::eval_list(const ast::Expr& e) {
  Value v;
  v.kind = Value::Kind::List;
  v.where = e.where;
  for (const auto& item : e.items) {
    Value x = eval(*item);
    if (!x.ok()) return Value::invalid(e.where);
    v.items.push_back(std::move(x));
  }
  return v;
}

Value ExprEvaluator::eval_range(const ast::Expr& e) {
  Value lo = eval(*e.items[0]);
  Value hi = eval(*e.items[1]);
  Value v = range_of(e, lo, hi);
  if (!v.ok() || e.items.size() != 3) return v;
  Value st = eval(*e.items[2]);  // `step`
  return stepped_range(e, v, st);
}

Value ExprEvaluator::range_of(const ast::Expr& e, Value& lo, Value& hi) {
  if (!lo.ok() || !hi.ok()) return Value::invalid(e.where);
  if (!is_number(lo) || !is_number(hi)) {
    error(e.where, "a range needs numbers at both ends");
    return Value::invalid(e.where);
  }
  if (lo.dim != hi.dim) {
    error(e.items[1]->where,
          "the ends of a range differ in units: " + describe_dim(lo.dim) + " and " +
              describe_dim(hi.dim),
          range_units_help(diag_.file().text(), e, lo, hi));
    return Value::invalid(e.where);
  }
  Value v;
  v.kind = Value::Kind::Range;
  v.where = e.where;
  v.items = {std::move(lo), std::move(hi)};
  return v;
}

Value ExprEvaluator::stepped_range(const ast::Expr& e, Value& range, Value& st) {
  if (!st.ok()) return Value::invalid(e.where);
  const Dim dim = range.items[0].dim;
  if (!is_number(st) || st.dim != dim) {
    error(e.items[2]->where,
          "the step of a range needs the units of its ends (" + describe_dim(dim) + "), got " +
              (is_number(st) ? describe_dim(st.dim) : describe_value(st)),
          "write e.g. `50 ms .. 100 ms step 10 ms`");
    return Value::invalid(e.where);
  }
  if (!(st.num > 0)) {
    error(e.items[2]->where,
          "the step of a range must be positive, got " + format_quantity(st.num, st.dim),
          "a range counts up from its start: write the smaller end first");
    return Value::invalid(e.where);
  }
  range.items.push_back(std::move(st));
  return std::move(range);
}

Value ExprEvaluator::eval_from(const ast::Expr& e) {
  Value t = eval(*e.items[0]);
  Value p = eval(*e.items[1]);
  if (!t.ok() || !p.ok()) return Value::invalid(e.where);
  // `line(from:, to:, duration:)` stays a layout-or-trajectory until it is used as one.
  if (t.kind == Value::Kind::Object && t.str == "line") {
    t = make_trajectory("line", t.fields, t.where);
    if (!t.ok()) return Value::invalid(e.where);
  }
  if (t.kind != Value::Kind::Trajectory) {
    error(e.items[0]->where,
          "`from` places a trajectory at its start, got " + describe_value(t) + " before it",
          "write e.g. `circle(radius: 0.5 m) from cf1.position + (0, 0, 1) m`");
    return Value::invalid(e.where);
  }
  auto start = vector3(p, Dim::length(), "the start after `from`");
  if (!start) return Value::invalid(e.where);
  auto spec = std::make_shared<TrajectorySpec>(*t.trajectory);
  spec->start_m = *start;
  t.trajectory = spec;
  t.where = e.where;
  return t;
}

std::optional<std::vector<Value>> ExprEvaluator::stepped_values(const Value& range,
                                                                const std::string& what,
                                                                long limit) {
  const Value& lo = range.items[0];
  const Value& hi = range.items[1];
  const Value& step = range.items[2];
  if (hi.num < lo.num) {
    error(range.where, what + " is empty (its end is before its start)",
          "write the smaller end first");
    return std::nullopt;
  }
  // A step that divides the span up to rounding still reaches the end.
  double count = std::floor((hi.num - lo.num) / step.num + 1e-9) + 1;
  if (count > static_cast<double>(limit)) {
    error(range.where,
          what + " has " + format_quantity(count, Dim::none()) +
              " values, more than the limit of " + std::to_string(limit),
          "take a larger step");
    return std::nullopt;
  }
  std::vector<Value> out;
  for (long i = 0; i < static_cast<long>(count); ++i) {
    Value v = Value::number(lo.num + static_cast<double>(i) * step.num, lo.dim, range.where);
    v.unit_text = lo.unit_text;
    out.push_back(std::move(v));
  }
  return out;
}

Value ExprEvaluator::apply_unit(Value v, const ast::Unit& u, SourceRange where) {
  if (!v.ok()) return v;
  auto scale = [&](Value& x) -> bool {
    if (!is_number(x)) {
      error(where, "a unit applies to numbers, not " + describe_value(x));
      return false;
    }
    if (!x.dim.dimensionless()) {
      error(u.where, "this value already has units (" + describe_dim(x.dim) + ")",
            "write the unit once");
      return false;
    }
    x.num *= u.to_si;
    x.dim = u.dim;
    x.unit_text = u.text;
    return true;
  };
  if (v.kind == Value::Kind::Tuple) {
    for (auto& item : v.items)
      if (!scale(item)) return Value::invalid(where);
    return v;
  }
  if (!scale(v)) return Value::invalid(where);
  v.where = where;
  return v;
}

Value ExprEvaluator::eval_name(const ast::Expr& e) {
  if (const Value* v = scopes_.lookup(e.text)) {
    Value copy = *v;
    copy.where = e.where;
    return copy;
  }
  for (std::size_t i = 0; i < state_.scenario->drones.size(); ++i) {
    if (state_.scenario->drones[i].name == e.text) {
      Value v;
      v.kind = Value::Kind::Drones;
      v.drones = {static_cast<int>(i)};
      v.str = e.text;
      v.where = e.where;
      return v;
    }
  }
  for (const auto& f : state_.scenario->fleets) {
    if (f.name == e.text) {
      Value v;
      v.kind = Value::Kind::Drones;
      v.drones = f.members;
      v.str = e.text;
      v.where = e.where;
      return v;
    }
  }
  if (e.text == "all") {
    Value v;
    v.kind = Value::Kind::Drones;
    for (std::size_t i = 0; i < state_.scenario->drones.size(); ++i)
      v.drones.push_back(static_cast<int>(i));
    v.str = "all";
    v.where = e.where;
    state_.all_uses.push_back({state_.scenario->drones.size(), e.where, diag_.file_ptr()});
    return v;
  }
  if (e.text == "true" || e.text == "false") return Value::boolean_value(e.text == "true", e.where);
  // A drone or fleet whose declaration failed was reported there; stay silent.
  if (state_.drone_names.count(e.text)) return Value::invalid(e.where);
  if (e.text == "pi") return Value::number(kPi, Dim::none(), e.where);
  // `cf4` of a fleet `cf` of 3 drones, or of a fleet whose declaration failed.
  std::size_t digits = e.text.find_last_not_of("0123456789");
  if (digits != std::string::npos && digits + 1 < e.text.size()) {
    std::string base = e.text.substr(0, digits + 1);
    bool declared = false;  // a drone or fleet `base` exists (its declaration did not fail)
    for (const auto& d : state_.scenario->drones) declared = declared || d.name == base;
    for (const auto& f : state_.scenario->fleets) declared = declared || f.name == base;
    if (state_.drone_names.count(base) && !declared) return Value::invalid(e.where);
    for (const auto& f : state_.scenario->fleets)
      if (f.name == base) {
        error(e.where, "unknown name `" + e.text + "`",
              "fleet `" + f.name + "` has " + std::to_string(f.members.size()) + " drone" +
                  (f.members.size() == 1 ? "" : "s") + ": `" + f.name + "1` .. `" + f.name +
                  std::to_string(f.members.size()) + "`");
        return Value::invalid(e.where);
      }
  }
  std::string help;
  if (e.text == "north" || e.text == "east" || e.text == "south" || e.text == "west") {
    help =
        "a compass bearing is an angle: 0 deg from north, 90 deg from east, 180 deg from "
        "south, 270 deg from west";
  } else {
    std::string near = closest_name(e.text, known_names());
    help = near.empty() ? "declare it before its use (`let`, `drone` or `fleet`)"
                        : "the closest known name is `" + near + "`";
  }
  error(e.where, "unknown name `" + e.text + "`", help);
  return Value::invalid(e.where);
}

Value ExprEvaluator::eval_unary(const ast::Expr& e) {
  Value x = eval(*e.items[0]);
  return apply_unary(e, x);
}

Value ExprEvaluator::apply_unary(const ast::Expr& e, Value& x) {
  if (!x.ok()) return Value::invalid(e.where);
  if (e.op == Tok::Ident) {  // not
    if (x.kind != Value::Kind::Bool) {
      error(e.items[0]->where, "`not` needs a truth value, got " + describe_value(x));
      return Value::invalid(e.where);
    }
    return Value::boolean_value(!x.boolean, e.where);
  }
  double sign = e.op == Tok::Minus ? -1 : 1;
  if (is_number(x)) {
    x.num *= sign;
  } else if (x.kind == Value::Kind::Tuple) {
    for (auto& item : x.items) item.num *= sign;
  } else {
    error(e.where, "cannot negate " + describe_value(x));
    return Value::invalid(e.where);
  }
  x.where = e.where;
  return x;
}

void ExprEvaluator::eval_binary(const ast::Expr& e, Value& acc) {
  Value b = eval(*e.items[1]);
  acc = combine(e, acc, b);
}

Value ExprEvaluator::combine(const ast::Expr& e, Value& a, Value& b) {
  const ast::Expr& re = *e.items[1];
  if (e.op == Tok::Ident) {  // and, or, implies
    if (!a.ok() || !b.ok()) return Value::invalid(e.where);
    for (const Value* x : {&a, &b}) {
      if (x->kind != Value::Kind::Bool) {
        error(x->where, "`" + e.text + "` needs truth values, got " + describe_value(*x),
              "signals such as `altitude(cf1)` are compared in `expect`");
        return Value::invalid(e.where);
      }
    }
    bool r = e.text == "and"  ? (a.boolean && b.boolean)
             : e.text == "or" ? (a.boolean || b.boolean)
                              : (!a.boolean || b.boolean);
    return Value::boolean_value(r, e.where);
  }
  if (!a.ok() || !b.ok()) return Value::invalid(e.where);
  Value r;
  r.where = e.where;
  switch (e.op) {
    case Tok::Plus:
    case Tok::Minus: {
      double sign = e.op == Tok::Plus ? 1 : -1;
      const char* verb = e.op == Tok::Plus ? "add" : "subtract";
      auto is_drones = [](const Value& x) {
        return x.kind == Value::Kind::Drones ||
               (x.kind == Value::Kind::List && !x.items.empty() &&
                std::all_of(x.items.begin(), x.items.end(),
                            [](const Value& i) { return i.kind == Value::Kind::Drones; }));
      };
      if (e.op == Tok::Minus && is_drones(a) && is_drones(b)) {
        // `cf - cf3`, `cf - [cf1, cf2]`: the drones of a that are not in b, in a's order.
        auto left = drones(a, "the left of `-`");
        auto right = drones(b, "the right of `-`");
        if (!left || !right) return Value::invalid(e.where);
        r.kind = Value::Kind::Drones;
        for (int d : *left)
          if (std::find(right->begin(), right->end(), d) == right->end()) r.drones.push_back(d);
        r.str = diag_.file().text().substr(e.begin, e.end - e.begin);
        if (r.drones.empty()) {
          error(e.where, "`" + r.str + "` leaves no drone", "take fewer drones away");
          return Value::invalid(e.where);
        }
        return r;
      }
      if (a.kind == Value::Kind::Object && a.str == "line" && b.kind == Value::Kind::Tuple &&
          std::any_of(a.fields.begin(), a.fields.end(),
                      [](const Value::Field& f) { return f.name == "to"; })) {
        a = make_trajectory("line", a.fields, a.where);  // a trajectory line, moved
        if (!a.ok()) return Value::invalid(e.where);
      }
      if (a.kind == Value::Kind::Trajectory && b.kind == Value::Kind::Tuple) {
        auto offset = vector3(b, Dim::length(), "a trajectory offset");
        if (!offset) return Value::invalid(e.where);
        auto spec = std::make_shared<TrajectorySpec>(*a.trajectory);
        spec->offset_m.x += sign * offset->x;
        spec->offset_m.y += sign * offset->y;
        spec->offset_m.z += sign * offset->z;
        if (spec->start_m) {  // `(c from p) + d` starts at p + d
          spec->start_m->x += sign * offset->x;
          spec->start_m->y += sign * offset->y;
          spec->start_m->z += sign * offset->z;
        }
        a.trajectory = spec;
        a.where = e.where;
        return a;
      }
      if (is_number(a) && is_number(b)) {
        if (a.dim != b.dim) {
          error(e.where,
                std::string("cannot ") + verb + " " + describe_dim(b.dim) +
                    (e.op == Tok::Plus ? " to " : " from ") + describe_dim(a.dim),
                "both sides need the same units");
          return Value::invalid(e.where);
        }
        r = Value::number(a.num + sign * b.num, a.dim, e.where);
        if (!std::isfinite(r.num)) {
          error(e.where, "the result is too large");
          return Value::invalid(e.where);
        }
        return r;
      }
      if (a.kind == Value::Kind::Tuple && b.kind == Value::Kind::Tuple) {
        if (a.items.size() != b.items.size()) {
          error(e.where, "cannot " + std::string(verb) + " vectors of " +
                             std::to_string(a.items.size()) + " and " +
                             std::to_string(b.items.size()) + " components");
          return Value::invalid(e.where);
        }
        r = a;
        for (std::size_t i = 0; i < a.items.size(); ++i) {
          if (a.items[i].dim != b.items[i].dim) {
            error(e.where,
                  std::string("cannot ") + verb + " " + describe_dim(b.items[i].dim) +
                      (e.op == Tok::Plus ? " to " : " from ") + describe_dim(a.items[i].dim),
                  "both sides need the same units");
            return Value::invalid(e.where);
          }
          r.items[i].num = a.items[i].num + sign * b.items[i].num;
        }
        r.where = e.where;
        return r;
      }
      if (a.kind == Value::Kind::String && b.kind == Value::Kind::String && e.op == Tok::Plus) {
        r.kind = Value::Kind::String;
        r.str = a.str + b.str;
        return r;
      }
      error(e.where, std::string("cannot ") + verb + " " + describe_value(b) +
                         (e.op == Tok::Plus ? " to " : " from ") + describe_value(a));
      return Value::invalid(e.where);
    }
    case Tok::Star:
    case Tok::Slash: {
      bool mul = e.op == Tok::Star;
      if (is_number(a) && is_number(b)) {
        if (!mul && b.num == 0) {
          error(re.where, "division by zero",
                "the divisor is zero here; check the values it is made of");
          return Value::invalid(e.where);
        }
        double v = mul ? a.num * b.num : a.num / b.num;
        if (!std::isfinite(v)) {
          error(e.where, "the result is too large");
          return Value::invalid(e.where);
        }
        return Value::number(v, mul ? a.dim * b.dim : a.dim / b.dim, e.where);
      }
      const Value* vec =
          a.kind == Value::Kind::Tuple ? &a : (mul && b.kind == Value::Kind::Tuple ? &b : nullptr);
      const Value* k = vec == &a ? &b : &a;
      if (vec && is_number(*k)) {
        if (!mul && k->num == 0) {
          error(re.where, "division by zero",
                "the divisor is zero here; check the values it is made of");
          return Value::invalid(e.where);
        }
        r = *vec;
        for (auto& item : r.items) {
          item.num = mul ? item.num * k->num : item.num / k->num;
          item.dim = mul ? item.dim * k->dim : item.dim / k->dim;
        }
        r.where = e.where;
        return r;
      }
      error(e.where, std::string("cannot ") + (mul ? "multiply " : "divide ") + describe_value(a) +
                         (mul ? " by " : " by ") + describe_value(b));
      return Value::invalid(e.where);
    }
    case Tok::Less:
    case Tok::LessEqual:
    case Tok::Greater:
    case Tok::GreaterEqual:
    case Tok::Equal:
    case Tok::NotEqual: {
      if (is_number(a) && is_number(b)) {
        if (a.dim != b.dim) {
          error(e.where, "cannot compare " + describe_dim(a.dim) + " with " + describe_dim(b.dim),
                "both sides need the same units");
          return Value::invalid(e.where);
        }
        bool res = e.op == Tok::Less           ? a.num < b.num
                   : e.op == Tok::LessEqual    ? a.num <= b.num
                   : e.op == Tok::Greater      ? a.num > b.num
                   : e.op == Tok::GreaterEqual ? a.num >= b.num
                   : e.op == Tok::Equal        ? a.num == b.num
                                               : a.num != b.num;
        return Value::boolean_value(res, e.where);
      }
      if ((e.op == Tok::Equal || e.op == Tok::NotEqual) && a.kind == b.kind &&
          (a.kind == Value::Kind::String || a.kind == Value::Kind::Bool)) {
        bool same = a.kind == Value::Kind::String ? a.str == b.str : a.boolean == b.boolean;
        return Value::boolean_value(e.op == Tok::Equal ? same : !same, e.where);
      }
      error(e.where, "cannot compare " + describe_value(a) + " with " + describe_value(b));
      return Value::invalid(e.where);
    }
    default:
      break;
  }
  error(e.where, "unsupported operator");
  return Value::invalid(e.where);
}

std::optional<double> ExprEvaluator::quantity(const Value& v, Dim dim, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.kind != Value::Kind::Number) {
    error(v.where,
          what + " needs " + (dim.dimensionless() ? "a number" : dim_kind(dim) + " units") +
              ", got " + describe_value(v),
          dim.dimensionless() ? "" : "write e.g. `" + example_quantity(dim) + "`");
    return std::nullopt;
  }
  if (v.dim != dim) {
    double shown = v.num;
    if (!v.unit_text.empty()) {
      if (auto u = find_unit(v.unit_text)) shown = v.num / u->to_si;
    }
    if (dim.dimensionless()) {
      error(v.where, what + " is a plain number, got " + describe_dim(v.dim),
            "drop the unit: write `" + format_quantity(shown, Dim::none()) + "`");
    } else {
      std::string kind = dim_kind(dim);
      std::string article =
          (kind[0] == 'a' || kind[0] == 'e' || kind[0] == 'i' || kind[0] == 'o' || kind[0] == 'u')
              ? "an "
              : "a ";
      std::string example = example_quantity(dim, shown);
      // Radio latencies and intervals are milliseconds: `latency 20` means 20 ms, not 20 s.
      if (dim == Dim::time() && v.dim.dimensionless() &&
          (what.find("latency") != std::string::npos || what.find("interval") != std::string::npos))
        example = format_quantity(shown, Dim::none()) + " ms";
      error(v.where, what + " needs " + kind + " units, got " + describe_dim(v.dim),
            "write " + article + kind + " such as `" + example + "`");
    }
    return std::nullopt;
  }
  return v.num;
}

std::optional<Vec3> ExprEvaluator::vector3(const Value& v, Dim dim, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.kind != Value::Kind::Tuple) {
    error(v.where, what + " needs a vector (x, y, z), got " + describe_value(v),
          "write e.g. `(0, 0, 1) " + si_symbol(dim) + "`");
    return std::nullopt;
  }
  if (v.items.size() != 3) {
    error(v.where, what + " needs 3 components (x, y, z), got " + std::to_string(v.items.size()),
          "write e.g. `(0, 0, 1) " + si_symbol(dim) + "`");
    return std::nullopt;
  }
  double c[3];
  for (int i = 0; i < 3; ++i) {
    const Value& item = v.items[i];
    bool some_right =
        std::any_of(v.items.begin(), v.items.end(), [&](const Value& x) { return x.dim == dim; });
    if (item.dim != dim && some_right) {
      const char* axis[] = {"x", "y", "z"};
      error(v.where,
            what + " mixes units: its " + axis[i] + " is " + describe_dim(item.dim) + ", not " +
                with_article(dim_kind(dim)),
            "write the unit once, after the parentheses: `(1, 0, 1) " + si_symbol(dim) + "`");
      return std::nullopt;
    }
    if (item.dim != dim) {
      error(v.where, what + " needs " + dim_kind(dim) + " units, got " + describe_dim(item.dim),
            "write e.g. `(0, 0, 1) " + si_symbol(dim) + "`");
      return std::nullopt;
    }
    c[i] = item.num;
  }
  // Far-off places and speeds are typos, and would only make the physics blow up.
  double limit = dim == Dim::length() ? 1000 : dim == Dim::speed() ? 50 : 1e9;
  for (double x : c) {
    if (std::fabs(x) > limit) {
      error(v.where,
            what + " is out of range: each component must be within " +
                format_quantity(limit, dim) + " of zero",
            "");
      return std::nullopt;
    }
  }
  return Vec3{c[0], c[1], c[2]};
}

std::optional<SimTime> ExprEvaluator::time_value(const Value& v, const std::string& what) {
  auto s = quantity(v, Dim::time(), what);
  if (!s) return std::nullopt;
  if (*s < 0) {
    error(v.where, what + " cannot be negative, got " + format_quantity(*s, Dim::time()),
          "times count from the start of the scenario, 0 s");
    return std::nullopt;
  }
  if (*s > 1e7) {
    error(v.where, what + " is too far in the future (" + format_quantity(*s, Dim::time()) + ")",
          "a scenario lasts at most 10000000 s");
    return std::nullopt;
  }
  return seconds_to_time(*s);
}

std::optional<bool> ExprEvaluator::truth(const Value& v, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.kind != Value::Kind::Bool) {
    error(v.where, what + " needs `true` or `false`, got " + describe_value(v));
    return std::nullopt;
  }
  return v.boolean;
}

std::optional<std::string> ExprEvaluator::text(const Value& v, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.kind != Value::Kind::String) {
    error(v.where, what + " needs a string, got " + describe_value(v), "write it in double quotes");
    return std::nullopt;
  }
  return v.str;
}

std::optional<int> ExprEvaluator::whole_number(const Value& v, const std::string& what) {
  auto n = quantity(v, Dim::none(), what);
  if (!n) return std::nullopt;
  if (*n != std::floor(*n) || std::fabs(*n) > 1e9) {
    error(v.where, what + " needs a whole number, got " + format_quantity(*n, Dim::none()));
    return std::nullopt;
  }
  return static_cast<int>(*n);
}

std::optional<DroneSet> ExprEvaluator::drones(const Value& v, const std::string& what) {
  if (!v.ok()) return std::nullopt;
  if (v.kind == Value::Kind::List && !v.items.empty() &&
      std::all_of(v.items.begin(), v.items.end(),
                  [](const Value& x) { return x.kind == Value::Kind::Drones; })) {
    // A list of drones is their union, in the order written, each once.
    DroneSet all;
    for (const auto& x : v.items)
      for (int d : x.drones)
        if (std::find(all.begin(), all.end(), d) == all.end()) all.push_back(d);
    return all;
  }
  if (v.kind != Value::Kind::Drones) {
    error(
        v.where, what + " needs drones, got " + describe_value(v),
        "name a drone (`cf1`), a fleet (`cf`), a member (`cf[2]`), a slice (`cf[1..4]`) or `all`");
    return std::nullopt;
  }
  if (v.drones.empty()) {
    error(v.where, what + " names no drone");
    return std::nullopt;
  }
  return v.drones;
}

std::optional<std::string> ExprEvaluator::word(const ast::Expr& e, const std::string& what) {
  if (e.kind == ast::Expr::Kind::Name && !scopes_.lookup(e.text)) return e.text;
  Value v = eval(e);
  if (!v.ok()) return std::nullopt;
  if (v.kind == Value::Kind::String) return v.str;
  error(e.where, what + " needs a name, got " + describe_value(v));
  return std::nullopt;
}

Value ExprEvaluator::eval_call(const ast::Expr& e) {
  const ast::Expr& callee = *e.items[0];
  if (callee.kind != ast::Expr::Kind::Name) {
    error(callee.where, "only named functions can be called here",
          "commands go in `at`: `at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)`");
    return Value::invalid(e.where);
  }
  std::vector<Value> args;
  for (const auto& a : e.args) {
    Value v = eval(*a.value);
    if (!v.ok()) return Value::invalid(e.where);
    args.push_back(std::move(v));
  }
  return call(e, args);
}

Value ExprEvaluator::call(const ast::Expr& e, const std::vector<Value>& args) {
  const std::string& f = e.items[0]->text;
  // Math on numbers; the trigonometric functions take angles.
  auto need = [&](std::size_t n) {
    if (args.size() != n) {
      error(e.where, "`" + f + "` takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                         ", got " + std::to_string(args.size()));
      return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (args[i].kind != Value::Kind::Number) {
        error(args[i].where, "`" + f + "` needs a number, got " + describe_value(args[i]));
        return false;
      }
    }
    return true;
  };
  auto result = [&](double v, Dim d) {
    if (!std::isfinite(v)) {
      error(e.where, "`" + f + "` has no finite value here");
      return Value::invalid(e.where);
    }
    return Value::number(v, d, e.where);
  };
  if (f == "sin" || f == "cos" || f == "tan") {
    if (!need(1)) return Value::invalid(e.where);
    if (args[0].dim != Dim::angle() && !args[0].dim.dimensionless()) {
      error(args[0].where, "`" + f + "` needs an angle, got " + describe_dim(args[0].dim),
            "write e.g. `" + f + "(30 deg)`");
      return Value::invalid(e.where);
    }
    double x = args[0].num;
    return result(f == "sin" ? std::sin(x) : f == "cos" ? std::cos(x) : std::tan(x), Dim::none());
  }
  if (f == "asin" || f == "acos" || f == "atan") {
    if (!need(1) || !quantity(args[0], Dim::none(), "`" + f + "`")) return Value::invalid(e.where);
    double x = args[0].num;
    return result(f == "asin"   ? std::asin(x)
                  : f == "acos" ? std::acos(x)
                                : std::atan(x),
                  Dim::angle());
  }
  if (f == "atan2") {
    if (!need(2)) return Value::invalid(e.where);
    if (args[0].dim != args[1].dim) {
      error(e.where, "`atan2` needs both arguments in the same units");
      return Value::invalid(e.where);
    }
    return result(std::atan2(args[0].num, args[1].num), Dim::angle());
  }
  if (f == "sqrt") {
    if (!need(1)) return Value::invalid(e.where);
    Dim d;
    for (int i = 0; i < Dim::kBaseCount; ++i) {
      if (args[0].dim.exp[i] % 2 != 0) {
        error(args[0].where, "the square root of " + describe_dim(args[0].dim) + " has no unit");
        return Value::invalid(e.where);
      }
      d.exp[i] = args[0].dim.exp[i] / 2;
    }
    if (args[0].num < 0) {
      error(args[0].where, "square root of a negative number");
      return Value::invalid(e.where);
    }
    return result(std::sqrt(args[0].num), d);
  }
  if (f == "abs" || f == "floor" || f == "ceil" || f == "round") {
    if (!need(1)) return Value::invalid(e.where);
    double x = args[0].num;
    double v = f == "abs"     ? std::fabs(x)
               : f == "floor" ? std::floor(x)
               : f == "ceil"  ? std::ceil(x)
                              : std::round(x);
    return result(v, args[0].dim);
  }
  if (f == "exp" || f == "log") {
    if (!need(1) || !quantity(args[0], Dim::none(), "`" + f + "`")) return Value::invalid(e.where);
    if (f == "log" && args[0].num <= 0) {
      error(args[0].where, "`log` needs a positive number");
      return Value::invalid(e.where);
    }
    return result(f == "exp" ? std::exp(args[0].num) : std::log(args[0].num), Dim::none());
  }
  if (f == "pow") {
    if (!need(2) || !quantity(args[1], Dim::none(), "the power")) return Value::invalid(e.where);
    double p = args[1].num;
    if (!args[0].dim.dimensionless()) {
      if (p != std::floor(p) || std::fabs(p) > 8) {
        error(args[1].where, "a quantity with units takes only small whole powers");
        return Value::invalid(e.where);
      }
      return result(std::pow(args[0].num, p), args[0].dim.pow(static_cast<int>(p)));
    }
    return result(std::pow(args[0].num, p), Dim::none());
  }
  if (f == "min" || f == "max" || f == "hypot") {
    if (args.empty()) {
      error(e.where, "`" + f + "` needs at least one argument");
      return Value::invalid(e.where);
    }
    double acc = f == "hypot" ? 0 : args[0].num;
    for (const auto& a : args) {
      if (a.kind != Value::Kind::Number || a.dim != args[0].dim) {
        error(a.where, "`" + f + "` needs numbers in the same units");
        return Value::invalid(e.where);
      }
      if (f == "min") acc = std::min(acc, a.num);
      if (f == "max") acc = std::max(acc, a.num);
      if (f == "hypot") acc = std::hypot(acc, a.num);
    }
    return result(acc, args[0].dim);
  }
  if (f == "len") {
    if (args.size() != 1 ||
        (args[0].kind != Value::Kind::List && args[0].kind != Value::Kind::Drones &&
         args[0].kind != Value::Kind::Tuple)) {
      error(e.where, "`len` takes one list, vector or set of drones");
      return Value::invalid(e.where);
    }
    double n = args[0].kind == Value::Kind::Drones ? args[0].drones.size() : args[0].items.size();
    return Value::number(n, Dim::none(), e.where);
  }
  if (is_trajectory_name(f)) {
    std::vector<Value::Field> fields;
    for (std::size_t i = 0; i < e.args.size(); ++i)
      fields.push_back({e.args[i].name, e.args[i].name_where, std::make_shared<Value>(args[i])});
    return make_trajectory(f, fields, e.where);
  }
  // Anything else is a constructor (a trajectory, a latency model, a layout, a box...):
  // keep its arguments for the statement that consumes it.
  Value obj;
  obj.kind = Value::Kind::Object;
  obj.str = f;
  obj.where = e.where;
  for (std::size_t i = 0; i < e.args.size(); ++i)
    obj.fields.push_back({e.args[i].name, e.args[i].name_where, std::make_shared<Value>(args[i])});
  return obj;
}

std::optional<Box> ExprEvaluator::box(const Value& b, const std::string& example) {
  CallArgs args(diag_, "box", b.fields, b.where);
  const Value* lo = args.require("min", "(-1, -1, 0) m");
  const Value* hi = args.require("max", "(1, 1, 2) m");
  args.finish();
  auto l = lo ? vector3(*lo, Dim::length(), "`min`") : std::nullopt;
  auto h = hi ? vector3(*hi, Dim::length(), "`max`") : std::nullopt;
  if (!l || !h) return std::nullopt;
  if (l->x >= h->x || l->y >= h->y || l->z >= h->z) {
    diag_.error(b.where, "a box needs `min` below `max` on every axis",
                "write e.g. `" + example + "`");
    return std::nullopt;
  }
  return Box{*l, *h};
}

void ExprEvaluator::eval_index(const ast::Expr& e, Value& acc) {
  Value index = eval(*e.items[1]);
  acc = pick(e, acc, index);
}

Value ExprEvaluator::pick(const ast::Expr& e, Value& base, Value& index) {
  if (!base.ok() || !index.ok()) return Value::invalid(e.where);
  auto pick = [&](const std::vector<int>* drones_list, const std::vector<Value>* values,
                  std::size_t size) -> Value {
    auto one = [&](const Value& iv) -> std::optional<std::size_t> {
      auto n = whole_number(iv, "an index");
      if (!n) return std::nullopt;
      if (*n < 1 || static_cast<std::size_t>(*n) > size) {
        error(iv.where,
              "index " + std::to_string(*n) + " is out of range 1.." + std::to_string(size),
              "counting starts at 1");
        return std::nullopt;
      }
      return static_cast<std::size_t>(*n - 1);
    };
    Value r;
    r.where = e.where;
    if (index.kind == Value::Kind::Range) {
      if (index.items.size() == 3) {
        error(index.where, "a slice takes no `step`", "write `cf[1..4]`");
        return Value::invalid(e.where);
      }
      auto lo = one(index.items[0]);
      auto hi = lo ? one(index.items[1]) : std::nullopt;
      if (!lo || !hi) return Value::invalid(e.where);
      if (*hi < *lo) {
        error(index.where, "the slice is empty (its end is before its start)");
        return Value::invalid(e.where);
      }
      if (drones_list) {
        r.kind = Value::Kind::Drones;
        r.str = base.str;
        for (std::size_t i = *lo; i <= *hi; ++i) r.drones.push_back((*drones_list)[i]);
      } else {
        r.kind = base.kind;
        for (std::size_t i = *lo; i <= *hi; ++i) r.items.push_back((*values)[i]);
      }
      return r;
    }
    auto i = one(index);
    if (!i) return Value::invalid(e.where);
    if (drones_list) {
      r.kind = Value::Kind::Drones;
      r.str = base.str;
      r.drones = {(*drones_list)[*i]};
      return r;
    }
    r = (*values)[*i];
    r.where = e.where;
    return r;
  };
  if (base.kind == Value::Kind::Drones) return pick(&base.drones, nullptr, base.drones.size());
  if (base.kind == Value::Kind::List || base.kind == Value::Kind::Tuple)
    return pick(nullptr, &base.items, base.items.size());
  error(e.items[0]->where, "cannot index " + describe_value(base),
        "index a fleet (`cf[2]`) or a list (`xs[1]`)");
  return Value::invalid(e.where);
}

void ExprEvaluator::eval_member(const ast::Expr& e, Value& acc) { acc = member_of(e, acc); }

Value ExprEvaluator::member_of(const ast::Expr& e, const Value& base) {
  if (!base.ok()) return Value::invalid(e.where);
  if (base.kind == Value::Kind::Drones) {
    if (e.text == "position") {
      if (base.drones.size() != 1) {
        error(e.where, "`.position` needs one drone, got " + std::to_string(base.drones.size()),
              "pick one: `cf[1].position`");
        return Value::invalid(e.where);
      }
      const Vec3& p = state_.scenario->drones[base.drones[0]].position_m;
      Value v;
      v.kind = Value::Kind::Tuple;
      v.where = e.where;
      for (double c : {p.x, p.y, p.z}) v.items.push_back(Value::number(c, Dim::length(), e.where));
      return v;
    }
    if (e.text == "count") return Value::number(base.drones.size(), Dim::none(), e.where);
    std::string near = closest_name(e.text, {"position", "count"});
    error(e.text_where, "drones have no property `" + e.text + "`",
          near.empty() ? "drones have `.position` and `.count`; commands go in `at`"
                       : "the closest known property is `" + near + "`");
    return Value::invalid(e.where);
  }
  if (base.kind == Value::Kind::Tuple && base.items.size() == 3 &&
      (e.text == "x" || e.text == "y" || e.text == "z")) {
    Value v = base.items[e.text == "x" ? 0 : e.text == "y" ? 1 : 2];
    v.where = e.where;
    return v;
  }
  error(e.text_where, describe_value(base) + " has no property `" + e.text + "`");
  return Value::invalid(e.where);
}

}  // namespace crazysim::dsl
