// The differential test's shrinker.
#include "tests/runtime/monitor/stl_shrink.h"

#include <algorithm>
#include <memory>
#include <tuple>
#include <vector>

namespace crazysim::rt::stl_ref {

namespace {

using dsl::Formula;
using dsl::FormulaPtr;
using Kind = Formula::Kind;

void preorder(const FormulaPtr& f, std::vector<FormulaPtr>& out) {
  out.push_back(f);
  for (const auto& c : f->children) preorder(c, out);
  if (f->anchor) preorder(f->anchor, out);
}

// `root` with the node `target` replaced (copies along the path only).
FormulaPtr replace(const FormulaPtr& root, const Formula* target, const FormulaPtr& with) {
  if (root.get() == target) return with;
  bool changed = false;
  auto copy = std::make_shared<Formula>(*root);
  for (auto& c : copy->children) {
    FormulaPtr r = replace(c, target, with);
    if (r != c) {
      c = r;
      changed = true;
    }
  }
  if (copy->anchor) {
    FormulaPtr r = replace(copy->anchor, target, with);
    if (r != copy->anchor) {
      copy->anchor = r;
      changed = true;
    }
  }
  return changed ? copy : root;
}

void fix_term(dsl::DroneTerm& t, int variable, int drone) {
  if (t.drone < 0 && t.variable == variable) t = dsl::DroneTerm{drone, -1};
}

// `f` with the drone variable replaced by a named drone.
FormulaPtr substitute(const FormulaPtr& f, int variable, int drone) {
  auto copy = std::make_shared<Formula>(*f);
  fix_term(copy->signal.drone, variable, drone);
  fix_term(copy->signal.other, variable, drone);
  for (auto& c : copy->children) c = substitute(c, variable, drone);
  if (copy->anchor) copy->anchor = substitute(copy->anchor, variable, drone);
  return copy;
}

bool is_temporal(const Formula& f) {
  return f.kind == Kind::Always || f.kind == Kind::Eventually || f.kind == Kind::Until ||
         f.kind == Kind::Dwell;
}

// Smaller is simpler: nodes, then windows that are not absolute, quantified drones, ticks,
// window spans and dwells, aggregates.
using Size = std::tuple<int, int, long, long, long, int>;

void measure(const Formula& f, const dsl::Expectation& e, long ticks, Size& s) {
  auto& [nodes, relative, drones, trace_ticks, spans, aggregates] = s;
  (void)trace_ticks;
  ++nodes;
  if ((is_temporal(f) || f.aggregate != dsl::Aggregate::None) &&
      f.window.base != dsl::Window::Base::Absolute)
    ++relative;
  if (is_temporal(f) || f.aggregate != dsl::Aggregate::None) {
    const long to_us = f.window.to_end ? ticks * kTickUs : f.window.to;
    spans += std::max<long>(0, (to_us - f.window.from) / kTickUs) + f.dwell / kTickUs;
  }
  if (f.aggregate != dsl::Aggregate::None) ++aggregates;
  if (f.kind == Kind::Quantified) drones += static_cast<long>(e.variables[f.variable].set.size());
  for (const auto& c : f.children) measure(*c, e, ticks, s);
  if (f.anchor) measure(*f.anchor, e, ticks, s);
}

Size size_of(const ShrinkCase& c) {
  Size s{0, 0, 0, static_cast<long>(c.trace.size()), 0, 0};
  measure(*c.expectation.formula, c.expectation, static_cast<long>(c.trace.size()), s);
  return s;
}

std::vector<ShrinkCase> candidates(const ShrinkCase& c) {
  std::vector<ShrinkCase> out;
  const FormulaPtr& root = c.expectation.formula;
  const auto with_formula = [&](const Formula* target, FormulaPtr replacement) {
    ShrinkCase n = c;
    n.expectation.formula = replace(root, target, replacement);
    out.push_back(std::move(n));
  };
  std::vector<FormulaPtr> nodes;
  preorder(root, nodes);
  for (const FormulaPtr& node : nodes) {
    const Formula& f = *node;
    // A node by one of its children.
    for (const auto& child : f.children) {
      if (f.kind == Kind::Quantified) {
        const auto& set = c.expectation.variables[f.variable].set;
        with_formula(&f, substitute(child, f.variable, set.front()));
        if (set.size() > 1) with_formula(&f, substitute(child, f.variable, set.back()));
      } else {
        with_formula(&f, child);
      }
    }
    const auto variant = [&](auto change) {
      auto copy = std::make_shared<Formula>(f);
      change(*copy);
      with_formula(&f, copy);
    };
    if (is_temporal(f) || f.aggregate != dsl::Aggregate::None) {
      const dsl::Window& w = f.window;
      if (w.base != dsl::Window::Base::Absolute)
        variant([](Formula& g) {
          g.window.base = dsl::Window::Base::Absolute;
          g.anchor = nullptr;
        });
      const dsl::SimTime end_us = static_cast<dsl::SimTime>(c.trace.size()) * kTickUs;
      const dsl::SimTime to_us = w.to_end ? std::max(end_us, w.from) : w.to;
      if (w.to_end)
        variant([&](Formula& g) {
          g.window.to_end = false;
          g.window.to = to_us;
        });
      if (to_us - w.from >= 2 * kTickUs) {
        const dsl::SimTime half = (to_us - w.from) / 2 / kTickUs * kTickUs;
        variant([&](Formula& g) {
          g.window.to_end = false;
          g.window.to = w.from + half;
        });
        variant([&](Formula& g) {
          g.window.to_end = false;
          g.window.to = to_us;
          g.window.from = w.from + half;
        });
      }
    }
    if (f.kind == Kind::Dwell && f.dwell > 0) {
      variant([](Formula& g) { g.dwell = 0; });
      variant([](Formula& g) { g.dwell = g.dwell / 2 / kTickUs * kTickUs; });
    }
    if (f.aggregate != dsl::Aggregate::None)
      variant([](Formula& g) {
        g.aggregate = dsl::Aggregate::None;
        g.window = dsl::Window{};
      });
    if (f.kind == Kind::Quantified) {
      const auto& set = c.expectation.variables[f.variable].set;
      for (std::size_t i = 0; set.size() > 1 && i < set.size(); ++i) {
        ShrinkCase n = c;
        auto& smaller = n.expectation.variables[f.variable].set;
        smaller.erase(smaller.begin() + static_cast<long>(i));
        auto copy = std::make_shared<Formula>(f);
        const int size = static_cast<int>(smaller.size());
        if (copy->quantifier == dsl::Quantifier::AtLeast) copy->count = std::min(copy->count, size);
        if (copy->quantifier == dsl::Quantifier::AtMost)
          copy->count = std::min(copy->count, size - 1);
        // The removed drone may be named elsewhere only through the variable: fine.
        n.expectation.formula = replace(root, &f, copy);
        out.push_back(std::move(n));
      }
    }
  }
  // The trace cut short (keeping at least one tick).
  for (std::size_t keep : {c.trace.size() / 2, c.trace.size() * 9 / 10, c.trace.size() - 1})
    if (keep >= 1 && keep < c.trace.size()) {
      ShrinkCase n = c;
      n.trace.resize(keep);
      out.push_back(std::move(n));
    }
  if (c.expectation.must_fail) {
    ShrinkCase n = c;
    n.expectation.must_fail = false;
    out.push_back(std::move(n));
  }
  return out;
}

}  // namespace

int node_count(const dsl::Formula& f) {
  int n = 1;
  for (const auto& c : f.children) n += node_count(*c);
  if (f.anchor) n += node_count(*f.anchor);
  return n;
}

ShrinkCase shrink(ShrinkCase start, const std::function<bool(const ShrinkCase&)>& still_fails,
                  int budget) {
  ShrinkCase best = std::move(start);
  bool improved = true;
  while (improved && budget > 0) {
    improved = false;
    const Size current = size_of(best);
    for (ShrinkCase& candidate : candidates(best)) {
      if (!(size_of(candidate) < current)) continue;
      if (--budget < 0) break;
      if (still_fails(candidate)) {
        best = std::move(candidate);
        improved = true;
        break;
      }
    }
  }
  return best;
}

}  // namespace crazysim::rt::stl_ref
