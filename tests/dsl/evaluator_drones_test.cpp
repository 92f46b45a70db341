#include <cmath>

#include "tests/dsl/formula_access.h"
#include "tests/dsl/scenario_fixture.h"

namespace crazysim::dsl {
namespace {

using Drones = testing::ScenarioTest;

TEST_F(Drones, DroneBlock) {
  Scenario s =
      ok("drone cf2 at (1, 0, 0) m {\n  model cf21_upgrade\n  controller mellinger\n"
         "  estimator kalman\n  mass 35 g\n  yaw 90 deg\n  param \"posCtlPid.xKp\" = 2.5\n}\n");
  const DroneSpec& d = s.drones[1];
  EXPECT_EQ(d.model, DroneModel::Cf21Upgrade);
  EXPECT_EQ(d.controller, ControllerKind::Mellinger);
  EXPECT_EQ(d.estimator, EstimatorKind::Kalman);
  ASSERT_TRUE(d.mass_kg);
  EXPECT_DOUBLE_EQ(*d.mass_kg, 0.035);
  EXPECT_NEAR(d.yaw_rad, M_PI / 2, 1e-12);
  ASSERT_EQ(d.params.size(), 1u);
  EXPECT_EQ(d.params[0].name, "posCtlPid.xKp");
  EXPECT_DOUBLE_EQ(d.params[0].value, 2.5);
}

TEST_F(Drones, BatteryBlockSetsTheCellOfEveryDroneOfTheBlock) {
  Scenario s =
      ok("fleet cf = line(count: 2, spacing: 1 m) {\n  battery { capacity 350 mAh; charge 60 % }\n"
         "}\ndrone cf9 at (5, 0, 0) m { battery { charge 0.25 } }\n",
         false);
  ASSERT_EQ(s.drones.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(s.drones[i].battery_capacity_C);
    EXPECT_NEAR(*s.drones[i].battery_capacity_C, 0.350 * 3600, 1e-9);
    ASSERT_TRUE(s.drones[i].battery_charge);
    EXPECT_NEAR(*s.drones[i].battery_charge, 0.6, 1e-12);
  }
  EXPECT_FALSE(s.drones[2].battery_capacity_C);  // unset: the model's 250 mAh
  ASSERT_TRUE(s.drones[2].battery_charge);
  EXPECT_NEAR(*s.drones[2].battery_charge, 0.25, 1e-12);
}

TEST_F(Drones, DecksBesideThePositioningOne) {
  Scenario s =
      ok("fleet r = line(count: 2, spacing: 1 m, origin: (0, 2, 0) m) {\n  deck multiranger\n  "
         "deck zranger\n}\n"
         "drone top at (3, 0, 0) m { deck multiranger; positioning flowdeck }\n");
  ASSERT_EQ(s.drones.size(), 4u);
  EXPECT_FALSE(s.drones[0].has_deck(DeckKind::Multiranger));  // cf1 of the header
  EXPECT_TRUE(s.drones[1].has_deck(DeckKind::Multiranger));
  EXPECT_TRUE(s.drones[1].has_deck(DeckKind::Zranger));
  EXPECT_EQ(s.drones[1].decks[0].where.line, 5);
  EXPECT_TRUE(s.drones[3].has_deck(DeckKind::Multiranger));
  EXPECT_FALSE(s.drones[3].has_deck(DeckKind::Zranger));
  EXPECT_EQ(errors("drone a at (1, 0, 0) m { deck lighthouse }\n"),
            "4:31 unknown deck `lighthouse`\n");
  EXPECT_EQ(errors("drone a at (1, 0, 0) m { deck flow }\n"),
            "4:31 the flow deck is a positioning deck\n");
  EXPECT_EQ(errors("drone a at (1, 0, 0) m {\n  deck zranger\n  deck zranger\n}\n"),
            "6:8 `a` already has a zranger deck (line 5)\n");
  EXPECT_EQ(errors("drone a at (1, 0, 0) m { deck zranger; positioning flowdeck }\n"),
            "4:31 `a` has a flow deck: a Z-ranger cannot go under it too\n");
}

TEST_F(Drones, EveryControllerOfTheFirmware) {
  for (const char* c : {"pid", "mellinger", "indi", "brescianini", "lee"}) {
    Scenario s = ok(std::string("drone cf2 at (1, 0, 0) m { controller ") + c + " }\n");
    EXPECT_STREQ(name_of(s.drones[1].controller), c);
  }
}

TEST_F(Drones, Layouts) {
  Scenario s =
      ok("scenario \"l\"\nfleet a = line(count: 3, spacing: 50 cm, origin: (0, 1, 0) m)\n"
         "fleet b = ring(count: 4, radius: 2 m, center: (10, 0, 0) m)\n"
         "fleet c = points([(0, 5, 0) m, (1, 5, 0) m])\n"
         "fleet d = line(count: 2, spacing: 1 m, direction: (0, 1, 0), origin: (20, 0, 0) m)\n",
         false);
  ASSERT_EQ(s.drones.size(), 11u);
  EXPECT_EQ(s.drones[2].name, "a3");
  EXPECT_DOUBLE_EQ(s.drones[2].position_m.x, 1.0);
  EXPECT_DOUBLE_EQ(s.drones[2].position_m.y, 1.0);
  EXPECT_NEAR(s.drones[4].position_m.y, 2, 1e-12);  // b2 at 90 degrees
  EXPECT_NEAR(s.drones[4].position_m.x, 10, 1e-12);
  EXPECT_EQ(s.drones[8].name, "c2");
  EXPECT_DOUBLE_EQ(s.drones[10].position_m.y, 1);
  ASSERT_EQ(s.fleets.size(), 4u);
  EXPECT_EQ(s.fleets[1].members, (DroneSet{3, 4, 5, 6}));
}

TEST_F(Drones, FleetBlockConfiguresEveryMember) {
  Scenario s =
      ok("scenario \"f\"\nfleet cf = grid(rows: 1, cols: 3, spacing: 1 m) {\n  estimator kalman\n"
         "  param \"stabilizer.controller\" = 2\n}\n",
         false);
  for (const auto& d : s.drones) {
    EXPECT_EQ(d.estimator, EstimatorKind::Kalman);
    ASSERT_EQ(d.params.size(), 1u);
  }
}

TEST_F(Drones, NamesAndIteration) {
  Scenario s =
      ok("scenario \"f\"\nfleet cf = line(count: 4, spacing: 1 m)\n"
         "for d in cf[2..3] {\n  at 1 s: d.takeoff(height: 1 m)\n}\n"
         "at 2 s: cf3.land()\nat 3 s: cf[cf.count].land()\n"
         "at 4 s: cf1.go_to(position: cf2.position + (0, 0, 1) m)\n",
         false);
  ASSERT_EQ(s.timeline.size(), 5u);
  EXPECT_EQ(s.timeline[0].targets, DroneSet{1});
  EXPECT_EQ(s.timeline[1].targets, DroneSet{2});
  EXPECT_EQ(s.timeline[2].targets, DroneSet{2});
  EXPECT_EQ(s.timeline[3].targets, DroneSet{3});
  EXPECT_DOUBLE_EQ(std::get<GoTo>(s.timeline[4].body).position_m.x, 1);
  EXPECT_DOUBLE_EQ(std::get<GoTo>(s.timeline[4].body).position_m.z, 1);
}

TEST_F(Drones, AListOfDronesIsTheirUnion) {
  Scenario s =
      ok("drone cf2 at (1, 0, 0) m\ndrone cf3 at (2, 0, 0) m\n"
         "at 1 s: [cf3, cf1, cf3].takeoff(height: 1 m)\nexpect separation([cf1, cf2]) >= 0.2 m\n");
  ASSERT_EQ(s.timeline.size(), 1u);
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.timeline[0].targets, (DroneSet{2, 0}));
  EXPECT_EQ(testing::body(s.expectations[0]).signal.set, (DroneSet{0, 1}));
}

TEST_F(Drones, DroneLimit) {
  EXPECT_EQ(errors("scenario \"f\"\nfleet cf = grid(rows: 30, cols: 30, spacing: 1 m)\n", false),
            "2:12 the grid holds 900 drones, more than 500\n");
}

TEST_F(Drones, Errors) {
  EXPECT_EQ(errors("drone cf2 at (1, 0, 0) m { mass 2 kg }\n"),
            "4:33 a Crazyflie's mass must be above 0 and at most 1 kg, got 2 kg\n");
  EXPECT_EQ(errors("drone cf2 at (1, 0, 0) m { model cf3 }\n"), "4:34 unknown model `cf3`\n");
  EXPECT_EQ(errors("fleet cf = grid(rows: 2, spacing: 1 m)\n"), "4:12 `grid` needs `cols`\n");
  EXPECT_EQ(
      errors("drone cf2 at (5000, 0, 0) m\n"),
      "4:14 a drone position is out of range: each component must be within 1000 m of zero\n");
  EXPECT_EQ(errors("let x = 1e308 m + 1e308 m\n"), "4:9 the result is too large\n");
  EXPECT_EQ(errors("drone all at (1, 0, 0) m\n"),
            "4:7 `all` is reserved and cannot name a drone\n");
}

// The UKF fuses only a flow deck (and the barometer) and starts its estimate at the origin:
// a UKF drone without the deck, or starting elsewhere, gets a warning (it still flies).
TEST_F(Drones, AUkfDroneWithoutAFlowDeckOrAwayFromTheOriginIsAWarning) {
  const std::string head = "scenario \"t\"\nduration 20 s\n";
  LoadResult fine =
      load_ok(head + "drone cf9 at (0, 0, 0) m { positioning flowdeck; estimator ukf }\n", false);
  EXPECT_TRUE(fine.diagnostics.empty()) << testing::diagnostics_text(fine);
  LoadResult r = load_ok(head +
                             "drone cf8 at (0, 0, 0) m { estimator ukf }\n"
                             "drone cf9 at (1, 0, 0) m { positioning flowdeck; estimator ukf }\n",
                         false);
  ASSERT_EQ(r.diagnostics.size(), 2u) << testing::diagnostics_text(r);
  for (const auto& d : r.diagnostics) EXPECT_EQ(d.severity, Diagnostic::Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].message,
            "the UKF of `cf8` fuses no motion capture or perfect positioning: it dead-reckons");
  EXPECT_EQ(r.diagnostics[1].message,
            "the UKF of `cf9` starts its estimate at (0, 0, 0) m, yaw 0, not where the drone "
            "starts");
  EXPECT_EQ(r.diagnostics[0].where.line, 3);
  EXPECT_EQ(r.diagnostics[1].where.line, 4);
}

}  // namespace
}  // namespace crazysim::dsl
