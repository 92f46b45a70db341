// Small builders of dsl::Formula trees for the STL tests (the reference's unit tests, the
// random generator and the shrinker), so a test reads like the formula it builds.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "dsl/scenario.h"

namespace crazysim::rt::stl_build {

using dsl::Formula;
using dsl::FormulaPtr;

inline dsl::DroneTerm drone(int d) { return dsl::DroneTerm{d, -1}; }
inline dsl::DroneTerm var(int v) { return dsl::DroneTerm{-1, v}; }

inline dsl::Signal signal(dsl::SignalKind kind, dsl::DroneTerm who = {}) {
  dsl::Signal s;
  s.kind = kind;
  s.drone = who;
  return s;
}

inline dsl::Signal set_signal(dsl::SignalKind kind, dsl::DroneSet set, bool among_flying = false) {
  dsl::Signal s;
  s.kind = kind;
  s.set = std::move(set);
  s.among_flying = among_flying;
  return s;
}

// Windows, times in us.
inline dsl::Window absolute(dsl::SimTime from_us, dsl::SimTime to_us) {
  return dsl::Window{dsl::Window::Base::Absolute, from_us, to_us, false};
}
inline dsl::Window absolute_to_end(dsl::SimTime from_us) {
  return dsl::Window{dsl::Window::Base::Absolute, from_us, 0, true};
}
inline dsl::Window relative(dsl::SimTime from_us, dsl::SimTime to_us) {
  return dsl::Window{dsl::Window::Base::Relative, from_us, to_us, false};
}
inline dsl::Window anchored(dsl::SimTime from_us, dsl::SimTime to_us, bool to_end = false) {
  return dsl::Window{dsl::Window::Base::Anchored, from_us, to_us, to_end};
}

inline FormulaPtr compare(dsl::Signal s, dsl::CompareOp op, double threshold,
                          std::string unit = "m", dsl::Aggregate aggregate = dsl::Aggregate::None,
                          dsl::Window aggregate_window = absolute_to_end(0)) {
  auto f = std::make_shared<Formula>();
  f->kind = Formula::Kind::Compare;
  f->signal = std::move(s);
  f->op = op;
  f->threshold = threshold;
  f->unit = std::move(unit);
  f->aggregate = aggregate;
  f->window = aggregate_window;
  return f;
}

inline FormulaPtr boolean(dsl::Signal s) {
  auto f = std::make_shared<Formula>();
  f->kind = Formula::Kind::Bool;
  f->signal = std::move(s);
  return f;
}

inline FormulaPtr node(Formula::Kind kind, std::initializer_list<FormulaPtr> children) {
  auto f = std::make_shared<Formula>();
  f->kind = kind;
  f->children.assign(children.begin(), children.end());
  return f;
}
inline FormulaPtr not_(FormulaPtr p) { return node(Formula::Kind::Not, {std::move(p)}); }
inline FormulaPtr and_(FormulaPtr p, FormulaPtr q) {
  return node(Formula::Kind::And, {std::move(p), std::move(q)});
}
inline FormulaPtr or_(FormulaPtr p, FormulaPtr q) {
  return node(Formula::Kind::Or, {std::move(p), std::move(q)});
}
inline FormulaPtr implies(FormulaPtr p, FormulaPtr q) {
  return node(Formula::Kind::Implies, {std::move(p), std::move(q)});
}

inline FormulaPtr temporal(Formula::Kind kind, std::initializer_list<FormulaPtr> children,
                           dsl::Window w, FormulaPtr anchor = nullptr) {
  auto f = std::make_shared<Formula>();
  f->kind = kind;
  f->children.assign(children.begin(), children.end());
  f->window = w;
  f->anchor = std::move(anchor);
  return f;
}
inline FormulaPtr always(FormulaPtr p, dsl::Window w, FormulaPtr anchor = nullptr) {
  return temporal(Formula::Kind::Always, {std::move(p)}, w, std::move(anchor));
}
inline FormulaPtr eventually(FormulaPtr p, dsl::Window w, FormulaPtr anchor = nullptr) {
  return temporal(Formula::Kind::Eventually, {std::move(p)}, w, std::move(anchor));
}
inline FormulaPtr until(FormulaPtr p, FormulaPtr q, dsl::Window w, FormulaPtr anchor = nullptr) {
  return temporal(Formula::Kind::Until, {std::move(p), std::move(q)}, w, std::move(anchor));
}
inline FormulaPtr dwell(FormulaPtr p, dsl::SimTime length_us, dsl::Window w,
                        FormulaPtr anchor = nullptr) {
  auto f = std::make_shared<Formula>(
      *temporal(Formula::Kind::Dwell, {std::move(p)}, w, std::move(anchor)));
  f->dwell = length_us;
  return f;
}

inline FormulaPtr quantified(dsl::Quantifier q, int variable, FormulaPtr body, int count = 0) {
  auto f = std::make_shared<Formula>();
  f->kind = Formula::Kind::Quantified;
  f->quantifier = q;
  f->variable = variable;
  f->count = count;
  f->children = {std::move(body)};
  return f;
}

inline dsl::Expectation expectation(FormulaPtr formula, std::vector<dsl::DroneVariable> vars = {}) {
  dsl::Expectation e;
  e.name = "e";
  e.formula = std::move(formula);
  e.variables = std::move(vars);
  return e;
}

}  // namespace crazysim::rt::stl_build
