// The one fixture the dsl tests share: scenario text in, the model or the diagnostics out.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "dsl/frontend.h"

namespace crazysim::dsl::testing {

// A scenario header with one drone, cf1 at the origin, and 20 s to fly.
inline const char* kHeader = "scenario \"t\"\nduration 20 s\ndrone cf1 at (0, 0, 0) m\n";

inline std::string diagnostics_text(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += format_diagnostic(d);
  return s;
}

class ScenarioTest : public ::testing::Test {
 protected:
  // Loads `body` (after kHeader unless `header` is false); expects no error.
  LoadResult load_ok(const std::string& body, bool header = true) {
    LoadResult r = load_scenario_text(header ? kHeader + body : body, "t.scn");
    EXPECT_TRUE(r.ok()) << diagnostics_text(r);
    return r;
  }
  Scenario ok(const std::string& body, bool header = true) {
    LoadResult r = load_ok(body, header);
    if (!r.ok() || r.variants.empty()) return Scenario{};
    return r.variants[0];
  }
  // The errors, one a line: "LINE:COL message".
  std::string errors(const std::string& body, bool header = true) {
    LoadResult r = load_scenario_text(header ? kHeader + body : body, "t.scn");
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.variants.empty());
    std::string s;
    for (const auto& d : r.diagnostics)
      s +=
          std::to_string(d.where.line) + ":" + std::to_string(d.where.col) + " " + d.message + "\n";
    return s;
  }
};

}  // namespace crazysim::dsl::testing
