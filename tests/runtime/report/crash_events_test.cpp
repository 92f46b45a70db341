// Every way a drone crashes is an event with its time and drone in every report: a kill, a
// brown-out, a collision (both drones), a tumble after a motor fault. Flown, then written
// as the terminal, JSON, JUnit and HTML reports.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "runtime/report/html_report.h"
#include "runtime/report/json_report.h"
#include "runtime/report/junit_report.h"
#include "runtime/report/terminal_text.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt::report {
namespace {

const RunResult& crashes() {
  static const RunResult r = rt::testing::fly(R"(
scenario "every crash"
duration 8 s
positioning perfect
drone killed at (0, 0, 0) m
drone empty at (0, 2, 0) m { battery { charge 1 % } }
drone a at (0, 4, 0) m
drone b at (2, 4, 0) m
drone motor at (0, 6, 0) m
at 0.5 s: all.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: killed.kill()
at 3 s: a.go_to(position: (3, 4, 1) m, duration: 3 s)
at 3 s: b.go_to(position: (-1, 4, 1) m, duration: 3 s)
at 3 s: motor.fault(motor: 1, thrust: 0 %)
expect not crashed(all)
)");
  return r;
}

// The first event of each drone: kind and time.
std::map<std::string, Event> first_events(const RunResult& r) {
  std::map<std::string, Event> out;
  for (const Event& e : r.events) out.emplace(e.drone, e);
  return out;
}

TEST(CrashEvents, EachCrashIsAnEventOfItsDrone) {
  const auto ev = first_events(crashes());
  ASSERT_EQ(ev.count("killed"), 1u);
  EXPECT_EQ(ev.at("killed").kind, "kill");
  EXPECT_NEAR(ev.at("killed").time_s, 3.0, 0.01);
  ASSERT_EQ(ev.count("empty"), 1u);
  EXPECT_EQ(ev.at("empty").kind, "brown_out");
  ASSERT_EQ(ev.count("a"), 1u);
  EXPECT_EQ(ev.at("a").kind, "collision");
  ASSERT_EQ(ev.count("b"), 1u);
  EXPECT_EQ(ev.at("b").kind, "collision");
  EXPECT_DOUBLE_EQ(ev.at("a").time_s, ev.at("b").time_s);
  ASSERT_EQ(ev.count("motor"), 1u);
  // A rotor gone: the drone flips; the supervisor's tumble or the floor's impact ends it.
  EXPECT_TRUE(ev.at("motor").kind == "tumble" || ev.at("motor").kind == "impact")
      << ev.at("motor").kind;
  EXPECT_EQ(crashes().verdict, Verdict::Fail);
}

TEST(CrashEvents, InEveryReport) {
  const RunResult& r = crashes();
  const std::string terminal = detail_lines(r, {});
  const std::string json = json_report({r});
  const std::string junit = junit_report({r});
  const std::string html = html_report({r});
  for (const auto& [drone, e] : first_events(r)) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f s: %s %s", e.time_s, drone.c_str(), e.kind.c_str());
    EXPECT_NE(terminal.find(t), std::string::npos) << t << "\n" << terminal;
    EXPECT_NE(junit.find(e.kind), std::string::npos) << e.kind;
    EXPECT_NE(html.find(e.kind), std::string::npos) << e.kind;
  }
  const ParsedJsonReport parsed = parse_json_report(json);
  ASSERT_TRUE(parsed.error.empty()) << parsed.error;
  ASSERT_EQ(parsed.runs.size(), 1u);
  EXPECT_EQ(parsed.runs[0].events.size(), r.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_EQ(parsed.runs[0].events[i].drone, r.events[i].drone);
    EXPECT_EQ(parsed.runs[0].events[i].kind, r.events[i].kind);
    EXPECT_NEAR(parsed.runs[0].events[i].time_s, r.events[i].time_s, 1e-9);
  }
}

}  // namespace
}  // namespace crazysim::rt::report
