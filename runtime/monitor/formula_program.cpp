#include "runtime/monitor/formula_program.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace crazysim::rt {
namespace {

using Kind = dsl::Formula::Kind;
constexpr double kInf = Robustness::kInf;

bool is_atom(Kind k) { return k == Kind::Compare || k == Kind::Bool; }
bool is_temporal(Kind k) {
  return k == Kind::Always || k == Kind::Eventually || k == Kind::Until || k == Kind::Dwell;
}
bool increasing(dsl::CompareOp op) {
  return op == dsl::CompareOp::Greater || op == dsl::CompareOp::GreaterEqual;
}
bool strict(dsl::CompareOp op) {
  return op == dsl::CompareOp::Less || op == dsl::CompareOp::Greater;
}

Robustness empty_window(bool always, int tick) {
  Robustness v;
  v.r = always ? kInf : -kInf;
  v.s = always ? 1 : -1;
  v.tick = tick;
  v.flags = Robustness::kVacuous;
  return v;
}

// Sliding minimum (or maximum) of x over windows [lo_k, hi_k] whose ends never decrease;
// `x` starts at tick `base`.
class SlidingExtreme {
 public:
  SlidingExtreme(const std::vector<Robustness>& x, int base, bool take_min)
      : x_(x), base_(base), min_(take_min), next_(base) {}
  // The extreme over [lo, hi] (lo <= hi, both inside x, not below an earlier call's).
  const Robustness& over(int lo, int hi) {
    while (next_ <= hi) {
      const Robustness& v = x_[static_cast<std::size_t>(next_ - base_)];
      // Drop the ones v beats: a later value that is at least as good wins over an earlier
      // one only when strictly better, since the earlier place wins ties.
      while (!q_.empty() && better(v, at(q_.back()))) q_.pop_back();
      q_.push_back(next_);
      ++next_;
    }
    while (q_.front() < lo) q_.pop_front();
    return at(q_.front());
  }

 private:
  const Robustness& at(int k) const { return x_[static_cast<std::size_t>(k - base_)]; }
  bool better(const Robustness& v, const Robustness& old) const {
    return min_ ? min_before(v, old) : max_before(v, old);
  }
  const std::vector<Robustness>& x_;
  int base_;
  bool min_;
  int next_;
  std::deque<int> q_;
};

// The quantifier's value over the values of its drones (reordered in place).
Robustness quantify(const dsl::Formula& f, std::vector<Robustness>& values, int tick) {
  const int m = static_cast<int>(values.size());
  int k = 0;  // the k-th largest
  bool negate = false;
  switch (f.quantifier) {
    case dsl::Quantifier::All:
      k = m;
      break;
    case dsl::Quantifier::Some:
      k = 1;
      break;
    case dsl::Quantifier::AtLeast:
      k = f.count;
      break;
    case dsl::Quantifier::AtMost:
      k = f.count + 1;
      negate = true;
      break;
  }
  Robustness out;
  if (k <= 0) {
    out = empty_window(true, tick);
  } else if (k > m) {
    out = empty_window(false, tick);
  } else {
    // The k-th largest value, then the smallest place among the values equal to it.
    std::nth_element(values.begin(), values.begin() + (k - 1), values.end(),
                     [](const Robustness& x, const Robustness& y) { return value_less(y, x); });
    const Robustness kth = values[static_cast<std::size_t>(k - 1)];
    out = kth;
    for (const Robustness& v : values)
      if (value_equal(v, kth) && place_less(v, out)) out = v;
  }
  return negate ? out.negated() : out;
}

}  // namespace

FormulaProgram::FormulaProgram(const dsl::Expectation& e, dsl::SimTime run_end,
                               const ObservedVariables& observed)
    : e_(e), run_ticks_(run_end / kTick) {
  for (const auto& v : e.variables) var_size_.push_back(static_cast<int>(v.set.size()));
  if (!e.formula) {
    problem_ = "the expectation has no formula";
    return;
  }
  build(*e.formula, -1, +1);
  for (const Node& n : nodes_)
    if (n.size > kMaxAssignments) {
      problem_ = "this expectation pairs every drone of one set with every drone of another: " +
                 std::to_string(n.size) + " combinations at each instant, more than " +
                 std::to_string(kMaxAssignments) + "; state it per set, or with fewer drones";
      return;
    }
  if (!nodes_[0].vars.empty()) {
    problem_ = "internal: the formula has a drone set that no quantifier binds";
    return;
  }
  // Firmware variables: their slots in the observations.
  for (Node& n : nodes_) {
    if (!is_atom(n.kind)) continue;
    const dsl::Signal& s = n.f->signal;
    if (s.kind != dsl::SignalKind::Log && s.kind != dsl::SignalKind::Param) continue;
    const ObservedVariable want{s.name, s.kind == dsl::SignalKind::Param};
    auto it = std::find(observed.begin(), observed.end(), want);
    n.slot = it == observed.end() ? -1 : static_cast<int>(it - observed.begin());
  }
  // Classify, children first (children have larger indices).
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
    Node& n = nodes_[i];
    if (is_atom(n.kind)) {
      n.pointwise = !(n.kind == Kind::Compare && n.f->aggregate != dsl::Aggregate::None);
    } else if (is_temporal(n.kind)) {
      n.pointwise = false;
    } else {
      n.pointwise = true;
      for (int c : n.kids) n.pointwise = n.pointwise && nodes_[c].pointwise;
    }
    n.folds = (n.kind == Kind::Always || n.kind == Kind::Eventually) &&
              n.f->window.base == dsl::Window::Base::Absolute && nodes_[n.kids[0]].pointwise;
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    Node& n = nodes_[i];
    if (!n.pointwise) continue;
    const bool top = n.parent < 0 || !nodes_[n.parent].pointwise;
    n.records = top && !(n.parent >= 0 && nodes_[n.parent].folds);
  }
  plan_needs(0, 0, 0);
  // Pointwise nodes, children first, for the online pass.
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i)
    if (nodes_[i].pointwise) order_.push_back(i);
  now_.resize(nodes_.size());
  fold_.resize(nodes_.size());
  folded_any_.resize(nodes_.size());
  kept_.resize(nodes_.size());
  acc_.resize(nodes_.size());
  set_signals_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const auto size = static_cast<std::size_t>(n.size);
    if (n.pointwise) now_[i].resize(size);
    if (n.folds) {
      fold_[i].assign(size, Robustness{});
      folded_any_[i].assign(size, 0);
    }
    if (n.records) kept_[i].resize(size);
    if (n.kind == Kind::Compare && !n.pointwise) acc_[i].resize(size);
  }
  // The margin trace follows the expectation's own clause, under its implicit quantifiers.
  {
    int c = 0;
    while (nodes_[c].kind == Kind::Quantified && nodes_[c].f->quantifier == dsl::Quantifier::All)
      c = nodes_[c].kids[0];
    if (nodes_[c].folds) {
      trace_node_ = c;
      const dsl::Window& w = nodes_[c].f->window;
      const long lo = w.from / kTick, hi = w.to_end ? run_ticks_ : w.to / kTick;
      trace_every_ = static_cast<int>(std::max<long>(1, (hi - lo) / 500));
    }
  }
  // The margin's unit.
  for (const Node& n : nodes_) {
    if (!is_atom(n.kind)) continue;
    // Atoms under an anchor choose a window, not the value.
    bool under_anchor = false;
    for (int p = static_cast<int>(&n - nodes_.data()); nodes_[p].parent >= 0; p = nodes_[p].parent)
      if (nodes_[nodes_[p].parent].anchor == p) under_anchor = true;
    if (under_anchor) continue;
    std::string u;
    bool has_unit = true;
    if (n.kind == Kind::Compare) {
      u = n.f->unit;
    } else if (n.f->signal.kind == dsl::SignalKind::Inside ||
               n.f->signal.kind == dsl::SignalKind::Outside) {
      u = "m";
    } else {
      has_unit = false;
    }
    if (!has_unit) {
      unit_mixed_ = true;
    } else if (!unit_set_) {
      unit_ = u;
      unit_set_ = true;
    } else if (u != unit_) {
      unit_mixed_ = true;
    }
  }
  if (unit_mixed_) unit_.clear();
  has_margin_ = unit_set_ && !unit_mixed_;
}

int FormulaProgram::build(const dsl::Formula& f, int parent, int polarity) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_[id].f = &f;
  nodes_[id].kind = f.kind;
  nodes_[id].parent = parent;
  nodes_[id].polarity = polarity;
  std::vector<int> vars;
  if (is_atom(f.kind)) {
    for (const dsl::DroneTerm* t : {&f.signal.drone, &f.signal.other})
      if (t->variable >= 0) vars.push_back(t->variable);
  }
  for (std::size_t k = 0; k < f.children.size(); ++k) {
    int p = polarity;
    if (f.kind == Kind::Not || (f.kind == Kind::Implies && k == 0) ||
        (f.kind == Kind::Quantified && f.quantifier == dsl::Quantifier::AtMost))
      p = -polarity;
    const int c = build(*f.children[k], id, p);
    nodes_[id].kids.push_back(c);
    for (int v : nodes_[c].vars) vars.push_back(v);
  }
  if (is_temporal(f.kind) && f.window.base == dsl::Window::Base::Anchored && f.anchor) {
    // The event's first instant: judged as written (a missing value does not hold).
    const int c = build(*f.anchor, id, +1);
    nodes_[id].kids.push_back(c);
    nodes_[id].anchor = c;
    for (int v : nodes_[c].vars) vars.push_back(v);
  }
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  if (f.kind == Kind::Quantified)
    vars.erase(std::remove(vars.begin(), vars.end(), f.variable), vars.end());
  Node& n = nodes_[id];
  n.vars = vars;
  n.size = 1;
  for (int v : vars) {
    n.size *= std::max(1, var_size_.at(static_cast<std::size_t>(v)));
    if (n.size > kMaxAssignments) break;  // refused in the constructor
  }
  if (n.size > kMaxAssignments) return id;  // refused in the constructor
  // Each child's assignment for each of ours (a quantifier's child: for each slot too).
  const int slots =
      f.kind == Kind::Quantified ? var_size_.at(static_cast<std::size_t>(f.variable)) : 1;
  n.kid_assign.resize(n.kids.size());
  std::vector<int> mine(vars.size());
  for (std::size_t c = 0; c < n.kids.size(); ++c) {
    const Node& kid = nodes_[n.kids[c]];
    auto& map = n.kid_assign[c];
    map.resize(static_cast<std::size_t>(n.size) * static_cast<std::size_t>(slots));
    for (int a = 0; a < n.size; ++a) {
      // Decode ours: the last variable varies fastest.
      int rest = a;
      for (int i = static_cast<int>(vars.size()) - 1; i >= 0; --i) {
        const int sz = var_size_[static_cast<std::size_t>(vars[i])];
        mine[static_cast<std::size_t>(i)] = rest % sz;
        rest /= sz;
      }
      for (int slot = 0; slot < slots; ++slot) {
        int index = 0;
        for (int v : kid.vars) {
          int value = 0;
          if (f.kind == Kind::Quantified && v == f.variable) {
            value = slot;
          } else {
            auto it = std::find(vars.begin(), vars.end(), v);
            value = mine[static_cast<std::size_t>(it - vars.begin())];
          }
          index = index * var_size_[static_cast<std::size_t>(v)] + value;
        }
        map[static_cast<std::size_t>(a * slots + slot)] = index;
      }
    }
  }
  return id;
}

void FormulaProgram::plan_needs(int node, long lo, long hi) {
  Node& n = nodes_[node];
  // Clipped to the run; a range that starts after it stays empty (lo > hi).
  lo = std::max<long>(lo, 0);
  hi = std::min<long>(hi, run_ticks_);
  if (lo > hi) lo = hi + 1;
  n.need_lo = static_cast<int>(lo);
  n.need_hi = static_cast<int>(hi);
  const dsl::Window& w = n.f->window;
  const long a = w.from / kTick;
  const long b = w.to_end ? run_ticks_ : w.to / kTick;
  for (std::size_t c = 0; c < n.kids.size(); ++c) {
    const int kid = n.kids[c];
    if (kid == n.anchor || !is_temporal(n.kind)) {
      if (kid == n.anchor)
        plan_needs(kid, 0, run_ticks_);
      else
        plan_needs(kid, lo, hi);
      continue;
    }
    if (w.base == dsl::Window::Base::Anchored) {
      plan_needs(kid, 0, run_ticks_);
    } else if (w.base == dsl::Window::Base::Absolute) {
      if (n.kind == Kind::Until && c == 0)
        plan_needs(kid, std::min(lo, a), std::max(hi, b));
      else
        plan_needs(kid, a, b);
    } else {  // relative
      if (n.kind == Kind::Until && c == 0)
        plan_needs(kid, lo, hi + b);
      else
        plan_needs(kid, lo + a, w.to_end ? run_ticks_ : hi + b);
    }
  }
}

int FormulaProgram::slot_of_var(int node, int var, int assign) const {
  const Node& n = nodes_[node];
  for (int i = static_cast<int>(n.vars.size()) - 1; i >= 0; --i) {
    const int sz = var_size_[static_cast<std::size_t>(n.vars[i])];
    if (n.vars[i] == var) return assign % sz;
    assign /= sz;
  }
  return 0;
}

int FormulaProgram::drone_of(const dsl::DroneTerm& t, int node, int assign) const {
  if (t.variable < 0) return t.drone;
  const auto& set = e_.variables[static_cast<std::size_t>(t.variable)].set;
  return set[static_cast<std::size_t>(slot_of_var(node, t.variable, assign))];
}

Robustness FormulaProgram::no_value(const Node& n, int node, int a, int tick) const {
  Robustness v;
  v.r = n.polarity > 0 ? -kInf : kInf;
  v.s = n.polarity > 0 ? -1 : 1;
  v.tick = tick;
  v.a = static_cast<std::int16_t>(a);
  v.atom = static_cast<std::int16_t>(node);
  v.flags = Robustness::kNoValue;
  return v;
}

Robustness FormulaProgram::compare_value(const Node& n, double x, int a, int b, int tick) const {
  Robustness v;
  const int node = static_cast<int>(&n - nodes_.data());
  if (std::isnan(x)) return no_value(n, node, a, tick);
  v.r = increasing(n.f->op) ? x - n.f->threshold : n.f->threshold - x;
  v.s = strict(n.f->op) ? -1 : 1;
  v.tick = tick;
  v.a = static_cast<std::int16_t>(a);
  v.b = static_cast<std::int16_t>(b);
  v.atom = static_cast<std::int16_t>(node);
  return v;
}

Robustness FormulaProgram::atom_now(int node, int assign, int tick,
                                    const std::vector<DroneObservation>& drones) {
  const Node& n = nodes_[node];
  const dsl::Signal& s = n.f->signal;
  if (n.kind == Kind::Bool) {
    const int d = drone_of(s.drone, node, assign);
    Robustness v;
    v.r = bool_signal(s, drones[static_cast<std::size_t>(d)]);
    v.s = s.kind == dsl::SignalKind::Outside ? -1 : 1;
    v.tick = tick;
    v.a = static_cast<std::int16_t>(d);
    v.atom = static_cast<std::int16_t>(node);
    return v;
  }
  SignalSample x;
  if (dsl::signal_is_of_set(s.kind))
    x = set_signals_[static_cast<std::size_t>(node)].sample(s, drones);
  else
    x = drone_signal(s, drones, drone_of(s.drone, node, assign), drone_of(s.other, node, assign),
                     n.slot);
  return compare_value(n, x.value, x.a, x.b, tick);
}

Robustness FormulaProgram::pointwise_now(int node, int assign, int tick) {
  const Node& n = nodes_[node];
  auto kid = [&](std::size_t c, int a) -> const Robustness& {
    return now_[static_cast<std::size_t>(n.kids[c])]
               [static_cast<std::size_t>(n.kid_assign[c][static_cast<std::size_t>(a)])];
  };
  switch (n.kind) {
    case Kind::Not:
      return kid(0, assign).negated();
    case Kind::And:
      return min_of(kid(0, assign), kid(1, assign));
    case Kind::Or:
      return max_of(kid(0, assign), kid(1, assign));
    case Kind::Implies: {
      const Robustness na = kid(0, assign).negated();
      return max_of(na, kid(1, assign));
    }
    case Kind::Quantified: {
      const int slots = var_size_[static_cast<std::size_t>(n.f->variable)];
      std::vector<Robustness>& values = scratch_;  // no allocation per tick
      values.clear();
      for (int s = 0; s < slots; ++s) {
        const int ka = n.kid_assign[0][static_cast<std::size_t>(assign * slots + s)];
        values.push_back(now_[static_cast<std::size_t>(n.kids[0])][static_cast<std::size_t>(ka)]);
      }
      return quantify(*n.f, values, tick);
    }
    default:
      return {};
  }
}

void FormulaProgram::observe(dsl::SimTime t, const std::vector<DroneObservation>& drones) {
  if (!problem_.empty()) return;
  const int k = static_cast<int>(t / kTick);
  if (k != ticks_) return;  // ticks arrive in order, one each
  ticks_ = k + 1;
  for (int node : order_) {
    const Node& n = nodes_[node];
    if (k < n.need_lo || k > n.need_hi) continue;
    auto& now = now_[static_cast<std::size_t>(node)];
    for (int a = 0; a < n.size; ++a)
      now[static_cast<std::size_t>(a)] =
          is_atom(n.kind) ? atom_now(node, a, k, drones) : pointwise_now(node, a, k);
    if (n.records)
      for (int a = 0; a < n.size; ++a)
        kept_[static_cast<std::size_t>(node)][static_cast<std::size_t>(a)].push_back(
            now[static_cast<std::size_t>(a)]);
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (n.folds) {
      const Node& kid = nodes_[static_cast<std::size_t>(n.kids[0])];
      if (k < kid.need_lo || k > kid.need_hi) continue;
      const bool always = n.kind == Kind::Always;
      for (int a = 0; a < n.size; ++a) {
        const auto ka = static_cast<std::size_t>(n.kid_assign[0][static_cast<std::size_t>(a)]);
        const Robustness& v = now_[static_cast<std::size_t>(n.kids[0])][ka];
        Robustness& f = fold_[i][static_cast<std::size_t>(a)];
        char& any = folded_any_[i][static_cast<std::size_t>(a)];
        if (!any) {
          f = v;
          any = 1;
        } else {
          f = always ? min_of(f, v) : max_of(f, v);
        }
      }
      if (static_cast<int>(i) == trace_node_ && (k - kid.need_lo) % trace_every_ == 0) {
        // The worst drone's value now (the implicit quantifiers are "for all").
        const auto& now = now_[static_cast<std::size_t>(n.kids[0])];
        double worst = kInf;
        for (const Robustness& v : now) worst = std::min(worst, v.r);
        if (std::isfinite(worst)) trace_.emplace_back(dsl::time_to_seconds(k * kTick), worst);
      }
    } else if (n.kind == Kind::Compare && !n.pointwise) {
      const dsl::Window& w = n.f->window;
      const long lo = w.from / kTick;
      const long hi = w.to_end ? run_ticks_ : w.to / kTick;
      if (k < lo || k > hi) continue;
      const dsl::Signal& s = n.f->signal;
      for (int a = 0; a < n.size; ++a) {
        SignalSample x;
        if (dsl::signal_is_of_set(s.kind))
          x = set_signals_[i].sample(s, drones);
        else
          x = drone_signal(s, drones, drone_of(s.drone, static_cast<int>(i), a),
                           drone_of(s.other, static_cast<int>(i), a), n.slot);
        if (std::isnan(x.value)) continue;
        Accumulator& acc = acc_[i][static_cast<std::size_t>(a)];
        ++acc.count;
        acc.sum += x.value;
        acc.sum_sq += x.value * x.value;
        if (acc.max_tick < 0 || x.value > acc.max.value) acc.max = x, acc.max_tick = k;
        if (acc.min_tick < 0 || x.value < acc.min.value) acc.min = x, acc.min_tick = k;
      }
    }
  }
}

void FormulaProgram::window_ticks(const dsl::Window& w, int k, int anchor, int& lo, int& hi) const {
  const int last = ticks_ - 1;
  const int a = static_cast<int>(w.from / kTick);
  const long b = w.to / kTick;
  switch (w.base) {
    case dsl::Window::Base::Absolute:
      lo = a;
      hi = w.to_end ? last : static_cast<int>(std::min<long>(b, last));
      break;
    case dsl::Window::Base::Relative:
      lo = k + a;
      hi = w.to_end ? last : static_cast<int>(std::min<long>(static_cast<long>(k) + b, last));
      break;
    case dsl::Window::Base::Anchored:
      if (anchor < 0) {
        lo = 1;
        hi = 0;
        return;
      }
      lo = anchor + a;
      hi = w.to_end ? last : static_cast<int>(std::min<long>(static_cast<long>(anchor) + b, last));
      break;
  }
  lo = std::max(lo, 0);
}

int FormulaProgram::anchor_tick(int node, int assign) const {
  const Node& n = nodes_[node];
  const int c =
      static_cast<int>(std::find(n.kids.begin(), n.kids.end(), n.anchor) - n.kids.begin());
  const int ka = n.kid_assign[static_cast<std::size_t>(c)][static_cast<std::size_t>(assign)];
  const std::vector<Robustness> v = signal(n.anchor, ka, 0, ticks_ - 1);
  for (std::size_t k = 0; k < v.size(); ++k)
    if (v[k].holds()) return static_cast<int>(k);
  return -1;
}

Robustness FormulaProgram::aggregate_value(int node, int assign) const {
  const Node& n = nodes_[node];
  const Accumulator& acc = acc_[static_cast<std::size_t>(node)][static_cast<std::size_t>(assign)];
  if (acc.count == 0) {
    const dsl::Signal& s = n.f->signal;
    const int d = dsl::signal_is_of_set(s.kind) ? -1 : drone_of(s.drone, node, assign);
    return no_value(n, node, d, 0);  // the tick is the one judged (see signal())
  }
  const double count = static_cast<double>(acc.count);
  const bool upper = !increasing(n.f->op);
  double value = 0;
  bool at_max = upper;
  switch (n.f->aggregate) {
    case dsl::Aggregate::Rms:
      value = std::sqrt(acc.sum_sq / count);
      break;
    case dsl::Aggregate::Mean:
      value = acc.sum / count;
      break;
    case dsl::Aggregate::Max:
      value = acc.max.value;
      at_max = true;
      break;
    case dsl::Aggregate::Min:
    case dsl::Aggregate::None:
      value = acc.min.value;
      at_max = false;
      break;
  }
  const SignalSample& s = at_max ? acc.max : acc.min;
  return compare_value(n, value, s.a, s.b, at_max ? acc.max_tick : acc.min_tick);
}

std::vector<Robustness> FormulaProgram::signal(int node, int assign, int lo, int hi) const {
  const Node& n = nodes_[node];
  const int last = ticks_ - 1;
  hi = std::min(hi, last);
  lo = std::max(lo, 0);
  std::vector<Robustness> out;
  if (lo > hi) return out;
  const auto width = static_cast<std::size_t>(hi - lo + 1);
  auto kid_assign = [&](std::size_t c) {
    return n.kid_assign[c][static_cast<std::size_t>(assign)];
  };
  if (n.records) {
    const auto& kept = kept_[static_cast<std::size_t>(node)][static_cast<std::size_t>(assign)];
    out.reserve(width);
    for (int k = lo; k <= hi; ++k) out.push_back(kept[static_cast<std::size_t>(k - n.need_lo)]);
    return out;
  }
  if (n.folds) {
    Robustness v = folded_any_[static_cast<std::size_t>(node)][static_cast<std::size_t>(assign)]
                       ? fold_[static_cast<std::size_t>(node)][static_cast<std::size_t>(assign)]
                       : empty_window(n.kind == Kind::Always, 0);
    if (v.flags & Robustness::kVacuous) v.tick = lo;
    out.assign(width, v);
    if (v.flags & Robustness::kVacuous)
      for (int k = lo; k <= hi; ++k) out[static_cast<std::size_t>(k - lo)].tick = k;
    return out;
  }
  switch (n.kind) {
    case Kind::Compare: {
      // One number over its window, the same at every tick; without a sample it has no
      // value, attained at the tick judged.
      const Robustness v = aggregate_value(node, assign);
      out.assign(width, v);
      if (v.flags & Robustness::kNoValue)
        for (int k = lo; k <= hi; ++k) out[static_cast<std::size_t>(k - lo)].tick = k;
      return out;
    }
    case Kind::Bool:
      return out;  // always online
    case Kind::Not: {
      out = signal(n.kids[0], kid_assign(0), lo, hi);
      for (auto& v : out) v = v.negated();
      return out;
    }
    case Kind::And:
    case Kind::Or:
    case Kind::Implies: {
      std::vector<Robustness> x = signal(n.kids[0], kid_assign(0), lo, hi);
      const std::vector<Robustness> y = signal(n.kids[1], kid_assign(1), lo, hi);
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (n.kind == Kind::And)
          x[i] = min_of(x[i], y[i]);
        else if (n.kind == Kind::Or)
          x[i] = max_of(x[i], y[i]);
        else
          x[i] = max_of(x[i].negated(), y[i]);
      }
      return x;
    }
    case Kind::Quantified: {
      const int slots = var_size_[static_cast<std::size_t>(n.f->variable)];
      std::vector<std::vector<Robustness>> kids;
      for (int s = 0; s < slots; ++s)
        kids.push_back(signal(
            n.kids[0], n.kid_assign[0][static_cast<std::size_t>(assign * slots + s)], lo, hi));
      std::vector<Robustness> values(static_cast<std::size_t>(slots));
      out.resize(width);
      for (std::size_t i = 0; i < width; ++i) {
        for (int s = 0; s < slots; ++s)
          values[static_cast<std::size_t>(s)] = kids[static_cast<std::size_t>(s)][i];
        out[i] = quantify(*n.f, values, lo + static_cast<int>(i));
      }
      return out;
    }
    default:
      break;
  }
  // Temporal operators.
  const dsl::Window& w = n.f->window;
  const bool always = n.kind == Kind::Always;
  const int anchor = w.base == dsl::Window::Base::Anchored ? anchor_tick(node, assign) : -1;
  const bool constant_window = w.base != dsl::Window::Base::Relative;
  const int child = n.kids[0];
  const int ca = kid_assign(0);
  out.resize(width);
  if (n.kind == Kind::Always || n.kind == Kind::Eventually) {
    if (constant_window) {
      int wlo = 0, whi = 0;
      window_ticks(w, lo, anchor, wlo, whi);
      const std::vector<Robustness> x = signal(child, ca, wlo, whi);
      for (int k = lo; k <= hi; ++k) {
        if (x.empty()) {
          out[static_cast<std::size_t>(k - lo)] = empty_window(always, k);
          continue;
        }
        if (k == lo) {
          Robustness m = x[0];
          for (const auto& v : x) m = always ? min_of(m, v) : max_of(m, v);
          out[0] = m;
        } else {
          out[static_cast<std::size_t>(k - lo)] = out[0];
        }
      }
      return out;
    }
    const int a = static_cast<int>(w.from / kTick);
    const std::vector<Robustness> x =
        signal(child, ca, lo + a, w.to_end ? last : hi + static_cast<int>(w.to / kTick));
    SlidingExtreme ext(x, lo + a, always);
    for (int k = lo; k <= hi; ++k) {
      int wlo = 0, whi = 0;
      window_ticks(w, k, -1, wlo, whi);
      if (wlo > whi)
        out[static_cast<std::size_t>(k - lo)] = empty_window(always, k);
      else
        out[static_cast<std::size_t>(k - lo)] = ext.over(wlo, whi);
    }
    return out;
  }
  if (n.kind == Kind::Dwell) {
    const int len = static_cast<int>((n.f->dwell + kTick - 1) / kTick);
    // The widest range of ticks any window here can cover.
    int span_lo = 0, span_hi = 0, tmp = 0;
    window_ticks(w, lo, anchor, span_lo, tmp);
    window_ticks(w, hi, anchor, tmp, span_hi);
    const std::vector<Robustness> x = signal(child, ca, span_lo, span_hi);
    // m[j]: the minimum over j .. j + len, for every start j that fits.
    std::vector<Robustness> m;
    if (!x.empty() && static_cast<int>(x.size()) > len) {
      SlidingExtreme mins(x, span_lo, true);
      for (int j = span_lo; j + len <= span_hi; ++j) m.push_back(mins.over(j, j + len));
    }
    SlidingExtreme best(m, span_lo, false);
    for (int k = lo; k <= hi; ++k) {
      int wlo = 0, whi = 0;
      window_ticks(w, k, anchor, wlo, whi);
      const int jlo = wlo, jhi = whi - len;
      if (jlo > jhi || m.empty()) {
        out[static_cast<std::size_t>(k - lo)] = empty_window(false, k);
        continue;
      }
      if (constant_window && k > lo) {
        out[static_cast<std::size_t>(k - lo)] = out[0];
        continue;
      }
      out[static_cast<std::size_t>(k - lo)] = best.over(jlo, jhi);
    }
    return out;
  }
  // Until: max over j in W(k) of min(psi at j, min of phi over k .. j).
  const int psi = n.kids[1];
  const int pa = kid_assign(1);
  // psi over the windows' ticks; phi from the first tick judged to the last window tick.
  int a0 = 0, b0 = 0, a1 = 0, b1 = 0;
  window_ticks(w, lo, anchor, a0, b0);
  window_ticks(w, hi, anchor, a1, b1);
  const int qlo = std::min(a0, a1), qhi = std::max(b0, b1);
  const int span_lo = std::min(lo, qlo), span_hi = std::max(hi, qhi);
  const std::vector<Robustness> phi = signal(child, ca, span_lo, span_hi);
  const std::vector<Robustness> q = signal(psi, pa, qlo, qhi);
  auto phi_at = [&](int k) -> const Robustness& {
    return phi[static_cast<std::size_t>(k - span_lo)];
  };
  auto q_at = [&](int k) -> const Robustness& { return q[static_cast<std::size_t>(k - qlo)]; };
  for (int k = lo; k <= hi; ++k) {
    int wlo = 0, whi = 0;
    window_ticks(w, k, anchor, wlo, whi);
    Robustness best = empty_window(false, k);
    bool any = false;
    Robustness run;
    bool run_any = false;
    // min of phi over k .. j grows with j from k; for j < k it is empty (+inf).
    for (int j = std::min(wlo, k); j <= whi; ++j) {
      if (j >= k) {
        run = run_any ? min_of(run, phi_at(j)) : phi_at(j);
        run_any = true;
      }
      if (j < wlo) continue;
      Robustness cand = q_at(j);
      if (run_any) cand = min_of(cand, run);
      best = any ? max_of(best, cand) : cand;
      any = true;
    }
    out[static_cast<std::size_t>(k - lo)] = best;
  }
  return out;
}

Robustness FormulaProgram::evaluate() const {
  if (!problem_.empty() || ticks_ == 0) return empty_window(true, 0);
  return signal(0, 0, 0, 0).at(0);
}

}  // namespace crazysim::rt
