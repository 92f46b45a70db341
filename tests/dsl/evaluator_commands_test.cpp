#include <cmath>

#include "tests/dsl/scenario_fixture.h"

namespace crazysim::dsl {
namespace {

using Commands = testing::ScenarioTest;

TEST_F(Commands, EveryCommand) {
  Scenario s = ok(
      "at 1 s: cf1.takeoff(height: 1 m, velocity: 0.5 m/s)\n"
      "at 2 s {\n  cf1.go_to(position: (1, 0, 0) m, relative: true, linear: true, duration: 3 s)\n"
      "  cf1.set \"posCtlPid.xKp\" = 2.5\n}\n"
      "at 5 s: cf1.hover(velocity: (0.2, 0, 0) m/s, z: 0.8 m, yaw_rate: 10 deg/s, rate: 20 Hz, "
      "until: 6 s)\n"
      "at 6 s: cf1.velocity((0, 0.1, 0) m/s, until: 7 s)\n"
      "at 7 s: cf1.stop()\n"
      "at 8 s: cf1.fault(motor: 2, thrust: 50 %)\n"
      "at 9 s: cf1.battery(voltage: 3.3 V)\n"
      "at 10 s: cf1.radio_outage(for: 2 s)\n"
      "at 12 s: cf1.land(height: 0.1 m, duration: 3 s)\n"
      "at 16 s: cf1.kill()\n");
  ASSERT_EQ(s.timeline.size(), 11u);
  EXPECT_DOUBLE_EQ(*std::get<Takeoff>(s.timeline[0].body).velocity_mps, 0.5);
  const auto& g = std::get<GoTo>(s.timeline[1].body);
  EXPECT_TRUE(g.relative);
  EXPECT_TRUE(g.linear);
  EXPECT_DOUBLE_EQ(g.duration_s, 3);
  const auto& p = std::get<SetParam>(s.timeline[2].body);
  EXPECT_EQ(p.name, "posCtlPid.xKp");
  EXPECT_DOUBLE_EQ(p.value, 2.5);
  EXPECT_EQ(s.timeline[2].time, 2000000);
  const auto& h = std::get<Hover>(s.timeline[3].body);
  EXPECT_DOUBLE_EQ(h.velocity_mps.x, 0.2);
  EXPECT_DOUBLE_EQ(h.z_m, 0.8);
  EXPECT_NEAR(h.yaw_rate_rps, 10 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(h.rate_hz, 20);
  EXPECT_EQ(h.until, 6000000);
  EXPECT_DOUBLE_EQ(std::get<Velocity>(s.timeline[4].body).velocity_mps.y, 0.1);
  EXPECT_TRUE(std::holds_alternative<Stop>(s.timeline[5].body));
  const auto& m = std::get<Fault>(s.timeline[6].body);
  EXPECT_EQ(m.kind, Fault::Kind::Motor);
  EXPECT_EQ(m.motor, 2);
  EXPECT_DOUBLE_EQ(m.thrust_share, 0.5);
  EXPECT_EQ(std::get<Fault>(s.timeline[7].body).kind, Fault::Kind::Battery);
  EXPECT_DOUBLE_EQ(std::get<Fault>(s.timeline[7].body).voltage_v, 3.3);
  EXPECT_DOUBLE_EQ(std::get<Fault>(s.timeline[8].body).duration_s, 2);
  EXPECT_DOUBLE_EQ(std::get<Land>(s.timeline[9].body).height_m, 0.1);
  EXPECT_EQ(std::get<Fault>(s.timeline[10].body).kind, Fault::Kind::Kill);
}

TEST_F(Commands, TimelineIsSortedStably) {
  Scenario s = ok("at 5 s: cf1.land()\nat 1 s: cf1.takeoff(height: 1 m)\nat 5 s: cf1.stop()\n");
  ASSERT_EQ(s.timeline.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<Takeoff>(s.timeline[0].body));
  EXPECT_TRUE(std::holds_alternative<Land>(s.timeline[1].body));
  EXPECT_TRUE(std::holds_alternative<Stop>(s.timeline[2].body));
}

TEST_F(Commands, Errors) {
  EXPECT_EQ(errors("at 1 s: cf1.takeoff(height: 1 m, duration: 2 s, velocity: 1 m/s)\n"),
            "4:59 give `duration` or `velocity`, not both\n");
  EXPECT_EQ(errors("at 1 s: cf1.takeoff(duration: -1 s)\n"),
            "4:31 `duration` must be positive, got -1 s\n");
  EXPECT_EQ(errors("at 1 s: broadcast cf1.fault(motor: 1, thrust: 0 %)\n"),
            "4:9 `fault` cannot be broadcast\n");
  EXPECT_EQ(errors("at 1 s: cf1.hover(z: 1 m)\n"), "4:9 `hover` needs `until`\n");
  EXPECT_EQ(errors("at 1 s: cf1.set \"nodot\" = 1\n"),
            "4:17 `nodot` is not a firmware parameter name\n");
  EXPECT_EQ(errors("at 1 s: 3.land()\n"),
            "4:9 expected a command such as `cf1.land(duration: 2 s)`, found a number `3`\n");
  EXPECT_EQ(errors("at 1 s: cf1.land\n"), "4:9 expected a command, found a value\n");
  EXPECT_EQ(errors("at 1 s { at 2 s: cf1.land() }\n"),
            "4:10 `at` cannot appear in an `at` block\n");
  EXPECT_EQ(errors("at -1 s: cf1.land()\n"), "4:4 the time of `at` cannot be negative, got -1 s\n");
}

TEST_F(Commands, AnUnnamedArgumentIsOneError) {
  EXPECT_EQ(errors("at 1 s: cf1.go_to((1, 0, 1) m)\n"), "4:19 `go_to` takes named arguments\n");
  EXPECT_EQ(errors("fleet cf = grid(2, 2, 1 m)\n"), "4:17 `grid` takes named arguments\n");
}

TEST_F(Commands, VelocitySetpointsToAMellingerDroneAreAWarning) {
  LoadResult r = load_ok(
      "drone cf2 at (1, 0, 0) m { controller mellinger }\n"
      "at 1 s: cf2.takeoff(height: 1 m)\n"
      "at 3 s: cf2.velocity((0.2, 0, 0) m/s, until: 4 s)\n"
      "at 4 s: [cf1, cf2].hover(z: 1 m, until: 5 s)\n"
      "at 5 s: cf1.hover(z: 1 m, until: 6 s)\n");
  ASSERT_EQ(r.variants.size(), 1u);
  ASSERT_EQ(r.diagnostics.size(), 2u) << testing::diagnostics_text(r);
  for (const auto& d : r.diagnostics) EXPECT_EQ(d.severity, Diagnostic::Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].where.line, 6);
  EXPECT_EQ(r.diagnostics[0].message,
            "`velocity` streams velocity setpoints, which the Mellinger controller of `cf2` does "
            "not track");
  EXPECT_EQ(r.diagnostics[1].where.line, 7);
}

// A `duration` too short for the plan: a takeoff, go_to or land still under way at the end
// is a warning at its line (the run still flies, and is cut short).
TEST_F(Commands, APlanPastTheEndIsAWarning) {
  const std::string head = "scenario \"t\"\nduration 5 s\ndrone cf1 at (0, 0, 0) m\n";
  LoadResult fine = load_ok(head +
                                "at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)\n"
                                "at 3 s: cf1.land(duration: 2 s)\n",
                            false);
  EXPECT_TRUE(fine.diagnostics.empty()) << testing::diagnostics_text(fine);
  LoadResult r = load_ok(head +
                             "at 1 s: cf1.takeoff(height: 1 m, velocity: 0.1 m/s)\n"
                             "at 2 s: cf1.go_to(position: (1, 0, 1) m, duration: 4 s)\n"
                             "at 3.5 s: cf1.land(duration: 2 s)\n",
                         false);
  ASSERT_EQ(r.diagnostics.size(), 2u) << testing::diagnostics_text(r);
  for (const auto& d : r.diagnostics) EXPECT_EQ(d.severity, Diagnostic::Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].where.line, 5);
  EXPECT_EQ(r.diagnostics[0].message,
            "`go_to` at 2 s takes 4 s and ends at 6 s, after the end of the scenario (5 s)");
  EXPECT_EQ(r.diagnostics[1].where.line, 6);
  EXPECT_EQ(r.diagnostics[1].help,
            "the flight stops at the end, mid-command: lengthen `duration` to at least 5.5 s, or "
            "start it earlier");
}

}  // namespace
}  // namespace crazysim::dsl
