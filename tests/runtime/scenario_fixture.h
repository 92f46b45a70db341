// The shared fixture of runtime tests: scenario text inline, flown to a result.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "dsl/frontend.h"
#include "runtime/sim/simulation.h"

namespace crazysim::rt::testing {

// Loads scenario text (its first variant); fails the test on diagnostics.
inline dsl::Scenario load(const std::string& text) {
  dsl::LoadResult r = dsl::load_scenario_text(text, "test.scn");
  std::string all;
  for (const auto& d : r.diagnostics) all += dsl::format_diagnostic(d);
  EXPECT_TRUE(r.ok()) << all;
  if (!r.ok() || r.variants.empty()) return dsl::Scenario{};
  return r.variants.front();
}

// Flies scenario text to the end.
inline RunResult fly(const std::string& text, int threads = 1) {
  RunOptions o;
  o.threads = threads;
  return run_scenario(load(text), o);
}

// The sample of a trace nearest to t (s).
inline std::size_t at_time(const DroneTrace& tr, double t_s) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < tr.t_s.size(); ++i)
    if (std::abs(tr.t_s[i] - t_s) < std::abs(tr.t_s[best] - t_s)) best = i;
  return best;
}

}  // namespace crazysim::rt::testing
