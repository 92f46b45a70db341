// Test helpers: the parts of an expectation's formula a test looks at.
#pragma once

#include "dsl/scenario.h"

namespace crazysim::dsl::testing {

// The formula under the quantifiers that bind its implicit sets: its temporal clause.
inline const Formula& clause(const Expectation& e) {
  const Formula* f = e.formula.get();
  // Quantifiers at the root are the implicit ones: a written one is inside the clause.
  while (f->kind == Formula::Kind::Quantified) f = f->children[0].get();
  return *f;
}

// What the clause judges: its first child.
inline const Formula& body(const Expectation& e) { return *clause(e).children.at(0); }

// The drones a signal's term stands for.
inline DroneSet drones_of(const Expectation& e, const DroneTerm& t) {
  if (t.variable >= 0) return e.variables.at(static_cast<std::size_t>(t.variable)).set;
  return {t.drone};
}

}  // namespace crazysim::dsl::testing
