// The evaluator through the front end: scenario text in, model or diagnostics out.
#include "dsl/evaluator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "dsl/frontend.h"
#include "tests/dsl/formula_access.h"

namespace crazysim::dsl {
namespace {

const char* kHeader = "scenario \"t\"\nduration 20 s\ndrone cf1 at (0, 0, 0) m\n";

std::string diagnostics_text(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics) s += format_diagnostic(d);
  return s;
}

Scenario ok(const std::string& body, bool header = true) {
  LoadResult r = load_scenario_text(header ? kHeader + body : body, "t.scn");
  EXPECT_TRUE(r.ok()) << diagnostics_text(r);
  if (!r.ok() || r.variants.empty()) return Scenario{};
  return r.variants[0];
}

// The messages only, one a line, "LINE:COL message".
std::string errors(const std::string& body, bool header = true) {
  LoadResult r = load_scenario_text(header ? kHeader + body : body, "t.scn");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.variants.empty());
  std::string s;
  for (const auto& d : r.diagnostics)
    s += std::to_string(d.where.line) + ":" + std::to_string(d.where.col) + " " + d.message + "\n";
  return s;
}

TEST(Evaluator, UnitsConvertToSi) {
  Scenario s =
      ok("at 1500 ms: cf1.takeoff(height: 50 cm, duration: 2 s)\n"
         "at 4 s: cf1.go_to(position: (10, 20, 1000) mm, yaw: 90 deg, duration: 1 s)\n");
  ASSERT_EQ(s.timeline.size(), 2u);
  EXPECT_EQ(s.timeline[0].time, 1500000);
  EXPECT_DOUBLE_EQ(std::get<Takeoff>(s.timeline[0].body).height_m, 0.5);
  const auto& g = std::get<GoTo>(s.timeline[1].body);
  EXPECT_DOUBLE_EQ(g.position_m.x, 0.01);
  EXPECT_DOUBLE_EQ(g.position_m.z, 1.0);
  EXPECT_NEAR(g.yaw_rad, M_PI / 2, 1e-12);
}

TEST(Evaluator, WrongDimensionsAreErrors) {
  EXPECT_EQ(errors("at 1 s: cf1.takeoff(height: 2 s)\n"),
            "4:29 `height` needs length units, got seconds\n");
  EXPECT_EQ(errors("let x = 1 m + 2 s\n"), "4:9 cannot add seconds to metres\n");
  EXPECT_EQ(errors("expect speed(cf1) >= 2 m\n"),
            "4:22 `speed` is metres per second and cannot be compared with metres\n");
  EXPECT_EQ(errors("seed 3 s\n"), "4:6 a seed is a plain number, got seconds\n");
}

TEST(Evaluator, ArithmeticLetAndMath) {
  Scenario s =
      ok("let h = 2 * 0.5 m + 10 cm\nlet t = sqrt(4) * 1 s\n"
         "at t: cf1.takeoff(height: h, duration: t / 2)\n");
  ASSERT_EQ(s.timeline.size(), 1u);
  EXPECT_EQ(s.timeline[0].time, 2000000);
  EXPECT_DOUBLE_EQ(std::get<Takeoff>(s.timeline[0].body).height_m, 1.1);
  EXPECT_DOUBLE_EQ(std::get<Takeoff>(s.timeline[0].body).duration_s, 1);
}

// `min` is both a unit (minutes) and a function: a call is the function.
TEST(Evaluator, MinIsAFunctionWhenCalled) {
  Scenario s = ok("let t = min(3 s, 0.1 min)\nat t: cf1.takeoff(height: 1 m)\n");
  ASSERT_EQ(s.timeline.size(), 1u);
  EXPECT_EQ(s.timeline[0].time, 3000000);
}

TEST(Evaluator, ForLoopsAndIf) {
  Scenario s = ok(
      "for i in 1..3 {\n  if i != 2 {\n    at i * 1 s: cf1.go_to(position: (i, 0, 1) m)\n  }\n}\n");
  ASSERT_EQ(s.timeline.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<GoTo>(s.timeline[1].body).position_m.x, 3);
  EXPECT_EQ(s.timeline[1].time, 3000000);
}

TEST(Evaluator, FleetsNamesAndSlices) {
  Scenario s = ok(
      "scenario \"f\"\nfleet cf = grid(rows: 2, cols: 3, spacing: 1 m) { controller mellinger }\n"
      "at 1 s: cf[2..3].takeoff(height: 1 m)\nat 2 s: cf[4].land()\nat 3 s: all.stop()\n"
      "at 4 s: broadcast cf.land()\nexpect separation(cf) >= 0.2 m\n",
      false);
  ASSERT_EQ(s.drones.size(), 6u);
  EXPECT_EQ(s.drones[4].name, "cf5");
  EXPECT_DOUBLE_EQ(s.drones[4].position_m.x, 1);
  EXPECT_DOUBLE_EQ(s.drones[4].position_m.y, 1);
  EXPECT_EQ(s.drones[0].controller, ControllerKind::Mellinger);
  ASSERT_EQ(s.fleets.size(), 1u);
  EXPECT_EQ(s.fleets[0].members.size(), 6u);
  EXPECT_EQ(s.timeline[0].targets, (DroneSet{1, 2}));
  EXPECT_EQ(s.timeline[1].targets, (DroneSet{3}));
  EXPECT_EQ(s.timeline[2].targets.size(), 6u);
  EXPECT_TRUE(s.timeline[3].broadcast);
  EXPECT_EQ(testing::body(s.expectations[0]).signal.kind, SignalKind::Separation);
}

TEST(Evaluator, OutOfRangeIndex) {
  EXPECT_EQ(
      errors("scenario \"f\"\nfleet cf = line(count: 3, spacing: 1 m)\nat 1 s: cf[4].land()\n",
             false),
      "3:12 index 4 is out of range 1..3\n");
}

TEST(Evaluator, UnknownNamesGetTheClosestOne) {
  LoadResult r =
      load_scenario_text(std::string(kHeader) + "at 1 s: cf2.takeoff(height: 1 m)\n", "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "unknown name `cf2`");
  EXPECT_EQ(r.diagnostics[0].help, "the closest known name is `cf1`");
  r = load_scenario_text(std::string(kHeader) + "at 1 s: cf1.takeof(height: 1 m)\n", "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].help, "the closest known command is `takeoff`");
  r = load_scenario_text(std::string(kHeader) + "at 1 s: cf1.takeoff(hieght: 1 m)\n", "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "`takeoff` has no argument `hieght`");
  EXPECT_EQ(r.diagnostics[0].help, "the closest known argument is `height`");
}

TEST(Evaluator, ExpectationDetails) {
  Scenario s =
      ok("drone cf2 at (1, 0, 0) m\n"
         "expect a: always altitude(cf1) <= 2 m from 3 s\n"
         "expect eventually not crashed(cf1) at 5 s\n"
         "expect rms tracking_error(cf1) <= 5 cm during 1 s .. 2 s\n"
         "expect 1 m >= altitude(cf1) implies landed(cf1) or flying(cf1)\n"
         "expect distance(cf1, cf2) >= 0.1 m fails\n");
  ASSERT_EQ(s.expectations.size(), 5u);
  EXPECT_EQ(s.expectations[0].name, "a");
  using testing::body;
  using testing::clause;
  EXPECT_EQ(clause(s.expectations[0]).kind, Formula::Kind::Always);
  EXPECT_EQ(clause(s.expectations[0]).window.from, 3000000);
  EXPECT_TRUE(clause(s.expectations[0]).window.to_end);
  EXPECT_EQ(clause(s.expectations[1]).kind, Formula::Kind::Eventually);
  EXPECT_EQ(clause(s.expectations[1]).window.from, 5000000);
  EXPECT_EQ(clause(s.expectations[1]).window.to, 5000000);
  EXPECT_FALSE(clause(s.expectations[1]).window.to_end);
  EXPECT_EQ(body(s.expectations[1]).kind, Formula::Kind::Not);
  EXPECT_EQ(body(s.expectations[2]).aggregate, Aggregate::Rms);
  EXPECT_DOUBLE_EQ(body(s.expectations[2]).threshold, 0.05);
  EXPECT_EQ(body(s.expectations[2]).window.to, 2000000);  // the aggregate's window
  const auto& imp = body(s.expectations[3]);
  EXPECT_EQ(imp.kind, Formula::Kind::Implies);
  EXPECT_EQ(imp.children[0]->op, CompareOp::LessEqual);  // flipped: altitude <= 1 m
  EXPECT_EQ(imp.children[1]->kind, Formula::Kind::Or);
  EXPECT_TRUE(s.expectations[4].must_fail);
  EXPECT_EQ(body(s.expectations[4]).signal.other.drone, 1);
}

TEST(Evaluator, TimesAfterTheEnd) {
  EXPECT_EQ(errors("at 25 s: cf1.land()\n"),
            "4:4 `at 25 s` is after the end of the scenario (20 s)\n");
}

TEST(Evaluator, NoDrone) {
  LoadResult r = load_scenario_text("scenario \"x\"\nduration 3 s\n", "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "the scenario has no drone");
}

TEST(Evaluator, NoCascadeFromABrokenLet) {
  EXPECT_EQ(errors("let h = 1 m + 1 s\nat 1 s: cf1.takeoff(height: h)\nat 2 s: cf1.go_to(position: "
                   "(h, 0, h))\n"),
            "4:9 cannot add seconds to metres\n");
}

TEST(Evaluator, LoopLimit) {
  EXPECT_EQ(errors("for i in 1..100000 { let x = i }\n"),
            "4:10 the loop runs 100000 times, more than the limit of 10000\n");
}

TEST(Evaluator, AFailingLoopBodyIsReportedOnceAndStops) {
  LoadResult r = load_scenario_text(
      std::string(kHeader) +
          "for a in 1..10000 {\n  for b in 1..10000 {\n    frobnicate a\n  }\n}\n",
      "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "unknown statement `frobnicate`");
}

TEST(Evaluator, EvaluationStepLimit) {
  std::string nested = "for a in 1..10000 { for b in 1..10000 { let x = a } }\n";
  std::string out = errors(nested);
  EXPECT_NE(out.find("too many evaluation steps"), std::string::npos) << out;
}

}  // namespace
}  // namespace crazysim::dsl

namespace crazysim::dsl {
namespace {

TEST(Sweeps, ParameterSweepMakesNamedVariants) {
  LoadResult r = load_scenario_text(
      std::string(kHeader) + "sweep latency in [0 ms, 20 ms, 50 ms]\nradio { latency latency }\n",
      "t.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  ASSERT_EQ(r.variants.size(), 3u);
  EXPECT_EQ(r.variants[0].variant, "latency=0ms");
  EXPECT_EQ(r.variants[1].variant, "latency=20ms");
  EXPECT_DOUBLE_EQ(r.variants[1].radios[0].uplink.a_s, 0.02);
  EXPECT_DOUBLE_EQ(r.variants[2].radios[0].downlink.a_s, 0.05);
}

TEST(Sweeps, SeedSweepAndStatisticalExpectation) {
  LoadResult r = load_scenario_text(std::string(kHeader) +
                                        "sweep seed in 1..4\n"
                                        "sweep ctrl in [\"pid\", \"mellinger\"]\n"
                                        "drone cf2 at (1, 0, 0) m { controller ctrl }\n"
                                        "expect altitude(cf1) <= 2 m in 95 % of seeds\n",
                                    "t.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  ASSERT_EQ(r.variants.size(), 8u);
  EXPECT_EQ(r.variants[0].variant, "seed=1,ctrl=pid");
  EXPECT_EQ(r.variants[1].variant, "seed=1,ctrl=mellinger");
  EXPECT_EQ(r.variants[7].seed, 4u);
  EXPECT_EQ(r.variants[1].drones[1].controller, ControllerKind::Mellinger);
  EXPECT_DOUBLE_EQ(*r.variants[0].expectations[0].seed_share, 0.95);
}

TEST(Sweeps, ErrorInOneVariantIsReportedOnce) {
  LoadResult r = load_scenario_text(
      std::string(kHeader) + "sweep h in [1 m, 20 m, 30 m]\nat 1 s: cf1.takeoff(height: h)\n",
      "t.scn");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 2u) << diagnostics_text(r);
  EXPECT_EQ(r.diagnostics[0].message,
            "`height` must be above 0 m and at most 10 m, got 20 m (in variant h=20m)");
  EXPECT_EQ(r.diagnostics[1].message,
            "`height` must be above 0 m and at most 10 m, got 30 m (in variant h=30m)");
  // An error all variants share is reported once, without a variant.
  r = load_scenario_text(std::string(kHeader) + "sweep h in [1 m, 2 m]\nlet x = 1 m + 1 s\n",
                         "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "cannot add seconds to metres");
}

TEST(Imports, DefinitionsFromAnotherFile) {
  std::string dir = ::testing::TempDir();
  {
    std::ofstream(dir + "common.scn") << "radio lossy { loss 5 % }\nlet hover_height = 1.2 m\n"
                                         "fleet cf = line(count: 2, spacing: 1 m)\n";
  }
  LoadResult r = load_scenario_text(
      "import \"common.scn\"\nscenario \"i\"\nduration 5 s\n"
      "drone x at (5, 0, 0) m { radio lossy }\n"
      "at 1 s: cf.takeoff(height: hover_height)\n",
      dir + "main.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  const Scenario& s = r.variants[0];
  EXPECT_EQ(s.drones.size(), 3u);
  EXPECT_EQ(s.radios[1].name, "lossy");
  EXPECT_DOUBLE_EQ(std::get<Takeoff>(s.timeline[0].body).height_m, 1.2);
}

TEST(Imports, ErrorsPointIntoTheImportedFile) {
  std::string dir = ::testing::TempDir();
  { std::ofstream(dir + "bad_common.scn") << "let a = 1 m\nat 1 s: cf1.land()\n"; }
  { std::ofstream(dir + "self.scn") << "import \"self.scn\"\n"; }
  LoadResult r =
      load_scenario_text("import \"bad_common.scn\"\n" + std::string(kHeader), dir + "m.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u) << diagnostics_text(r);
  EXPECT_EQ(r.diagnostics[0].file, dir + "bad_common.scn");
  EXPECT_EQ(r.diagnostics[0].where.line, 2);
  EXPECT_EQ(r.diagnostics[0].message, "`at` cannot appear in an imported file");
  r = load_scenario_text("import \"self.scn\"\n" + std::string(kHeader), dir + "m.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u) << diagnostics_text(r);
  EXPECT_NE(r.diagnostics[0].message.find("imports itself"), std::string::npos);
}

}  // namespace
}  // namespace crazysim::dsl
