#include "tests/dsl/formula_access.h"
#include "tests/dsl/scenario_fixture.h"

namespace crazysim::dsl {
namespace {

using Expect = testing::ScenarioTest;
using testing::body;
using testing::clause;
using testing::drones_of;

TEST_F(Expect, SignalsAndAggregates) {
  Scenario s =
      ok("drone cf2 at (1, 0, 0) m\n"
         "expect max speed(cf1) < 1 m/s\n"
         "expect mean tilt(all) <= 5 deg\n"
         "expect battery(cf1) > 3.2 V\n"
         "expect inside(cf1, box(min: (-1, -1, 0) m, max: (1, 1, 2) m))\n"
         "expect separation(all) >= 20 cm\n"
         "expect (altitude(cf1) <= 2 m and not crashed(cf2))\n");
  ASSERT_EQ(s.expectations.size(), 6u);
  EXPECT_EQ(body(s.expectations[0]).aggregate, Aggregate::Max);
  EXPECT_EQ(body(s.expectations[0]).op, CompareOp::Less);
  EXPECT_EQ(body(s.expectations[0]).unit, "m/s");
  EXPECT_EQ(body(s.expectations[1]).aggregate, Aggregate::Mean);
  EXPECT_NEAR(body(s.expectations[1]).threshold, 5 * 3.14159265358979 / 180, 1e-12);
  EXPECT_EQ(body(s.expectations[1]).unit, "rad");
  EXPECT_EQ(drones_of(s.expectations[1], body(s.expectations[1]).signal.drone), (DroneSet{0, 1}));
  EXPECT_EQ(body(s.expectations[2]).unit, "V");
  EXPECT_EQ(body(s.expectations[3]).signal.kind, SignalKind::Inside);
  EXPECT_DOUBLE_EQ(body(s.expectations[3]).signal.box.max_m.z, 2);
  EXPECT_DOUBLE_EQ(body(s.expectations[4]).threshold, 0.2);
  EXPECT_EQ(body(s.expectations[5]).kind, Formula::Kind::And);
  EXPECT_EQ(s.expectations[5].text, "(altitude(cf1) <= 2 m and not crashed(cf2))");
}

// `some(cf)`: for some drone of cf (the default is every drone); `outside` a box.
TEST_F(Expect, SomeDroneAndOutside) {
  Scenario s =
      ok("drone cf2 at (1, 0, 0) m\n"
         "expect eventually landed(some(all))\n"
         "expect outside(all, box(min: (2, 2, 0) m, max: (3, 3, 2) m))\n"
         "expect not crashed(all)\n");
  ASSERT_EQ(s.expectations.size(), 3u);
  ASSERT_EQ(s.expectations[0].formula->kind, Formula::Kind::Quantified);
  EXPECT_EQ(s.expectations[0].formula->quantifier, Quantifier::Some);
  EXPECT_EQ(drones_of(s.expectations[0], body(s.expectations[0]).signal.drone), (DroneSet{0, 1}));
  EXPECT_EQ(body(s.expectations[1]).signal.kind, SignalKind::Outside);
  EXPECT_EQ(s.expectations[2].formula->quantifier, Quantifier::All);
  EXPECT_NE(errors("drone cf2 at (1, 0, 0) m\nexpect separation(some(all)) >= 1 m\n").find("pairs"),
            std::string::npos);
}

// `clearance(cf)`: metres to the nearest obstacle or wall; in a world without any it could
// only hold, so it is refused there.
TEST_F(Expect, ClearanceNeedsSomethingToClear) {
  Scenario s = ok("expect min clearance(cf1) >= 30 cm\nworld { room (6, 4, 3) m }\n");
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(body(s.expectations[0]).signal.kind, SignalKind::Clearance);
  EXPECT_EQ(body(s.expectations[0]).unit, "m");
  EXPECT_DOUBLE_EQ(body(s.expectations[0]).threshold, 0.3);
  EXPECT_EQ(errors("expect clearance(cf1) >= 0.3 m\n"),
            "4:8 `clearance` measures the distance to obstacles and the room's walls, and this "
            "world has none: it would hold whatever the drones do\n");
  EXPECT_EQ(errors("world { room (6, 4, 3) m }\nexpect clearance(cf1) >= 3 s\n"),
            "5:26 `clearance` is metres and cannot be compared with seconds\n");
}

TEST_F(Expect, DefaultNamesAreStableAndUnique) {
  Scenario s = ok(
      "for i in 1..2 {\n  expect altitude(cf1) <= i * 1 m\n}\nexpect hold: landed(cf1) at 20 s\n");
  ASSERT_EQ(s.expectations.size(), 3u);
  EXPECT_EQ(s.expectations[0].name, "line5");
  EXPECT_EQ(s.expectations[1].name, "line5.2");
  EXPECT_EQ(s.expectations[2].name, "hold");
  EXPECT_EQ(body(s.expectations[1]).threshold, 2);
}

TEST_F(Expect, Errors) {
  EXPECT_EQ(errors("expect a: landed(cf1)\nexpect a: flying(cf1)\n"),
            "5:8 an expectation named `a` already exists (line 4)\n");
  EXPECT_EQ(errors("expect rms landed(cf1) <= 1 m\n"),
            "4:8 `rms` needs a numeric signal; `landed` is true or false\n");
  EXPECT_EQ(errors("expect distance(cf1) <= 1 m\n"), "4:8 `distance` takes 2 arguments, got 1\n");
  EXPECT_EQ(errors("expect separation(cf1) >= 1 m\n"),
            "4:19 `separation` needs at least two drones\n");
  EXPECT_EQ(errors("expect altitude(cf1) <= 2 m by 30 s\n"),
            "4:32 `by 30 s` is after the end of the scenario (20 s)\n");
  EXPECT_EQ(errors("expect eventually rms speed(cf1) <= 1 m/s\n"),
            "4:8 `eventually` does not apply to an aggregate\n");
  EXPECT_EQ(errors("expect max speed(cf1) <= 1 m/s at 3 s\n"),
            "4:32 an aggregate needs a window longer than an instant\n");
  EXPECT_EQ(errors("expect 3 m <= 4 m\n"),
            "4:8 a comparison in `expect` needs a signal on one side\n");
}

TEST_F(Expect, TheTextKeepsItsWindowAndTemporalForm) {
  Scenario s =
      ok("expect landed(cf1) during 9.5 s .. 10 s\n"
         "expect eventually altitude(cf1) >= 0.9 m by 4 s\n"
         "expect always altitude(cf1) <= 2 m\n"
         "expect altitude(cf1) <= 2 m from 1 s fails\n");
  ASSERT_EQ(s.expectations.size(), 4u);
  EXPECT_EQ(s.expectations[0].text, "landed(cf1) during 9.5 s .. 10 s");
  EXPECT_EQ(s.expectations[1].text, "eventually altitude(cf1) >= 0.9 m by 4 s");
  EXPECT_EQ(s.expectations[2].text, "always altitude(cf1) <= 2 m");
  EXPECT_EQ(s.expectations[3].text, "altitude(cf1) <= 2 m from 1 s");
}

}  // namespace
}  // namespace crazysim::dsl
