// The monitor on hand-made observations, expectations written in the language. The
// semantics these check is docs/verification.md ("What a verdict means"); the randomised
// differential test (stl_differential_test.cpp) holds the monitor to a reference of it.
#include "runtime/monitor/expectation_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "dsl/frontend.h"

namespace crazysim::rt {
namespace {

using dsl::kUsPerSecond;
using Set = std::function<void(double t_s, std::vector<DroneObservation>&)>;

// Loads `expect LINE` over drones named `names` (a 2 s scenario) and feeds observations
// from `set` at 1 kHz over [0, 2 s].
ExpectationResult judge(const std::string& line, const std::vector<std::string>& names,
                        const Set& set, double seconds = 2) {
  std::string text =
      "scenario \"t\"\nduration " + std::to_string(static_cast<int>(seconds)) + " s\n";
  for (std::size_t i = 0; i < names.size(); ++i)
    text += "drone " + names[i] + " at (" + std::to_string(i) + ", 0, 0) m\n";
  text += "expect " + line + "\n";
  dsl::LoadResult loaded = dsl::load_scenario_text(text, "t.scn");
  EXPECT_TRUE(loaded.ok()) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].message);
  if (!loaded.ok()) return {};
  static std::vector<dsl::Scenario> keep;  // the monitor refers to its expectation
  keep.push_back(loaded.variants.at(0));
  const dsl::Scenario& s = keep.back();
  ExpectationMonitor m(s.expectations.at(0), s.duration, names);
  EXPECT_EQ(m.problem(), "");
  std::vector<DroneObservation> obs(names.size());
  for (dsl::SimTime t = 0; t <= s.duration; t += 1000) {
    set(dsl::time_to_seconds(t), obs);
    m.observe(t, obs);
  }
  return m.result();
}

ExpectationResult one(const std::string& line, double (*z)(double)) {
  return judge(line, {"cf1"},
               [z](double t, std::vector<DroneObservation>& o) { o[0].position_m.z() = z(t); });
}

const std::vector<std::string> kFleet = {"a", "b", "c"};

TEST(ExpectationMonitor, AlwaysMarginIsTheWorstDistanceToTheThreshold) {
  auto r = one("altitude(cf1) <= 1.2 m", [](double t) { return 0.5 * t; });  // 1.0 m at 2 s
  EXPECT_EQ(r.verdict, Verdict::Pass);
  ASSERT_TRUE(r.margin);
  EXPECT_NEAR(*r.margin, 0.2, 1e-9);
  EXPECT_NEAR(*r.worst_time_s, 2.0, 1e-9);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"cf1"});
}

TEST(ExpectationMonitor, AlwaysFailsWithNegativeMargin) {
  auto r = one("altitude(cf1) <= 0.8 m", [](double t) { return 0.5 * t; });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.margin, -0.2, 1e-9);
}

TEST(ExpectationMonitor, EventuallyTakesTheBestInstantInItsWindow) {
  auto r = one("eventually altitude(cf1) >= 0.4 m by 1 s", [](double t) { return 0.5 * t; });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 0.1, 1e-9);
  r = one("eventually altitude(cf1) >= 0.6 m by 1 s", [](double t) { return 0.5 * t; });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.margin, -0.1, 1e-9);
}

TEST(ExpectationMonitor, DuringIgnoresSamplesOutsideTheWindow) {
  auto r = one("altitude(cf1) >= 0.5 m during 1 s .. 2 s", [](double t) { return 0.5 * t; });
  EXPECT_EQ(r.verdict, Verdict::Pass);  // exactly 0 at 1 s: `>=` holds there
  EXPECT_NEAR(*r.margin, 0.0, 1e-9);
  EXPECT_EQ(
      one("altitude(cf1) > 0.5 m during 1 s .. 2 s", [](double t) { return 0.5 * t; }).verdict,
      Verdict::Fail);
}

// `at T` between two ticks judges the sample that holds at T (sample and hold).
TEST(ExpectationMonitor, AnInstantBetweenTicksIsTheSampleBeforeIt) {
  auto r = one("altitude(cf1) <= 1 m at 10 s / 3 / 2", [](double t) { return t; });
  EXPECT_EQ(r.verdict, Verdict::Fail);  // 1.666.. s: the tick at 1.666 s
  EXPECT_NEAR(*r.margin, 1 - 1.666, 1e-9);
  EXPECT_NEAR(*r.worst_time_s, 1.666, 1e-9);
}

TEST(ExpectationMonitor, RmsIsJudgedOverTheWholeWindow) {
  auto r = one("rms altitude(cf1) <= 0.5 m", [](double) { return 0.3; });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 0.2, 1e-9);
  r = one("min altitude(cf1) >= 0.5 m during 1 s .. 2 s", [](double t) { return t; });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 0.5, 1e-9);
  EXPECT_NEAR(*r.worst_time_s, 1.0, 1e-9);
}

TEST(ExpectationMonitor, MustFailGivesXFailWhenItFails) {
  EXPECT_EQ(one("altitude(cf1) <= 0.1 m fails", [](double t) { return t; }).verdict,
            Verdict::XFail);
  EXPECT_EQ(one("altitude(cf1) <= 0.1 m fails", [](double) { return 0.0; }).verdict, Verdict::Fail);
}

// tracking_error without a reference has no value: under `always` that is the worst value,
// so the expectation fails with a note naming the signal, drone and time; also when it is
// marked `fails` (nothing was shown to fail).
TEST(ExpectationMonitor, NoValueFailsWithANote) {
  for (const char* line : {"tracking_error(cf1) <= 0.1 m", "tracking_error(cf1) <= 0.1 m fails",
                           "not (tracking_error(cf1) > 0.1 m)"}) {
    const ExpectationResult r = one(line, [](double) { return 1.0; });  // no reference
    EXPECT_EQ(r.verdict, Verdict::Fail) << line;
    EXPECT_FALSE(r.margin);
    EXPECT_TRUE(r.no_value);
    EXPECT_NE(r.note.find("no value: tracking_error of cf1 at 0.000 s"), std::string::npos)
        << r.note;
  }
  // Under `eventually` the instants without a value cannot help: the one with a value decides.
  auto r = judge("eventually tracking_error(cf1) <= 0.1 m", {"cf1"},
                 [](double t, std::vector<DroneObservation>& o) {
                   o[0].has_reference = t >= 1;
                   o[0].reference_m = {0, 0, 0.05};
                 });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 0.05, 1e-9);
}

// A side with no value is not dropped from `and`/`or`: `P and Q` fails where P fails.
TEST(ExpectationMonitor, ASideWithNoValueIsNotDropped) {
  auto low = [](double t, std::vector<DroneObservation>& o) {
    o[0].position_m.z() = t;  // breaks altitude <= 1 m after 1 s
  };
  auto r = judge("altitude(cf1) <= 1 m and tracking_error(cf1) <= 1 m", {"cf1"}, low);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  r = judge("altitude(cf1) <= 3 m or tracking_error(cf1) <= 1 m", {"cf1"}, low);
  EXPECT_EQ(r.verdict, Verdict::Pass);  // P alone passes: so does P or Q
}

TEST(ExpectationMonitor, SeparationNamesTheClosestPair) {
  auto r = judge("separation(all) >= 0.3 m", kFleet, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {1, 0, 1};
    o[2].position_m = {1.25, 0, 1};
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.margin, -0.05, 1e-9);
  EXPECT_EQ(r.worst_drones, (std::vector<std::string>{"b", "c"}));
}

TEST(ExpectationMonitor, BooleanCombinationHasNoMargin) {
  auto r = judge("eventually not landed(cf1)", {"cf1"},
                 [](double t, std::vector<DroneObservation>& o) { o[0].landed = t < 1; });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_FALSE(r.margin);
  r = judge("eventually not landed(cf1)", {"cf1"},
            [](double, std::vector<DroneObservation>& o) { o[0].landed = true; });
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

// --- fleets: a set no quantifier binds is "for every drone", outermost ----------------

TEST(ExpectationMonitorFleet, NotCrashedMeansNoDroneCrashed) {
  for (int culprit : {0, 2}) {
    auto r = judge("not crashed(all)", kFleet, [&](double t, std::vector<DroneObservation>& o) {
      for (auto& d : o) d.crashed = false;
      o[static_cast<std::size_t>(culprit)].crashed = t >= 1.0;
    });
    EXPECT_EQ(r.verdict, Verdict::Fail);
    EXPECT_EQ(r.worst_drones, std::vector<std::string>{culprit == 0 ? "a" : "c"});
    EXPECT_NEAR(*r.worst_time_s, 1.0, 1e-9);
  }
  auto r = judge("not crashed(all)", kFleet, [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.crashed = false;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
}

TEST(ExpectationMonitorFleet, NotInsideIsNoDroneInsideWithTheDepthAsMargin) {
  const std::string box = "box(min: (1, 1, 0) m, max: (2, 2, 2) m)";
  auto into = [](double t, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {-1, 0, 1};
    o[2].position_m = {t < 1 ? 0.0 : 1.2, 1.5, 1};  // 0.2 m deep in the box after 1 s
  };
  for (const std::string& line : {"not inside(all, " + box + ")", "outside(all, " + box + ")"}) {
    auto r = judge(line, kFleet, into);
    EXPECT_EQ(r.verdict, Verdict::Fail) << line;
    EXPECT_EQ(r.worst_drones, std::vector<std::string>{"c"});
    ASSERT_TRUE(r.margin);
    EXPECT_EQ(r.unit, "m");
    EXPECT_NEAR(*r.margin, -0.2, 1e-9);
  }
  auto r3 =
      judge("outside(all, " + box + ")", kFleet, [](double, std::vector<DroneObservation>& o) {
        o[0].position_m = {0.5, 1.5, 1};
        o[1].position_m = {-1, 0, 1};
        o[2].position_m = {3, 3, 3};
      });
  EXPECT_EQ(r3.verdict, Verdict::Pass);
  EXPECT_NEAR(*r3.margin, 0.5, 1e-9);
  EXPECT_EQ(r3.worst_drones, std::vector<std::string>{"a"});
}

// `eventually` under the implicit `all`: each drone must reach 1 m at some instant, not all
// at once; `eventually (all D: ...)` is "all at the same instant".
TEST(ExpectationMonitorFleet, EventuallyIsJudgedForEachDroneOnItsOwn) {
  auto up_in_turn = [](double t, std::vector<DroneObservation>& o) {
    for (int i = 0; i < 3; ++i)
      o[static_cast<std::size_t>(i)].position_m.z() = std::abs(t - 0.5 * (i + 1)) < 0.1 ? 1.2 : 0;
  };
  EXPECT_EQ(judge("eventually altitude(all) >= 1 m", kFleet, up_in_turn).verdict, Verdict::Pass);
  EXPECT_EQ(judge("eventually (all all: altitude(all) >= 1 m)", kFleet, up_in_turn).verdict,
            Verdict::Fail);
  auto b_stays = [&](double t, std::vector<DroneObservation>& o) {
    up_in_turn(t, o);
    o[1].position_m.z() = 0.9;
  };
  auto r = judge("eventually altitude(all) >= 1 m", kFleet, b_stays);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
  EXPECT_NEAR(*r.margin, -0.1, 1e-9);
}

TEST(ExpectationMonitorFleet, OrIsPerDrone) {
  auto r = judge("altitude(all) > 1 m or landed(all)", kFleet,
                 [](double, std::vector<DroneObservation>& o) {
                   o[0].position_m.z() = 0, o[0].landed = true;
                   o[1].position_m.z() = 1.5, o[1].landed = false;
                   o[2].position_m.z() = 1.5, o[2].landed = false;
                 });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  r = judge("altitude(all) > 1 m or landed(all)", kFleet,
            [](double, std::vector<DroneObservation>& o) {
              o[0].position_m.z() = 0, o[0].landed = true;
              o[1].position_m.z() = 1.5, o[1].landed = false;
              o[2].position_m.z() = 0.5, o[2].landed = false;  // neither high nor down
            });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"c"});
}

// The same set written in another order, or with repeats, is the same drone.
TEST(ExpectationMonitorFleet, TheSameSetInAnotherOrderIsTheSameDrone) {
  auto r = judge("altitude([c, a, b]) > 1 m or landed([a, b, c, a])", kFleet,
                 [](double, std::vector<DroneObservation>& o) {
                   o[0].position_m.z() = 0, o[0].landed = true;
                   o[1].position_m.z() = 1.5, o[1].landed = false;
                   o[2].position_m.z() = 1.5, o[2].landed = false;
                 });
  EXPECT_EQ(r.verdict, Verdict::Pass);
}

TEST(ExpectationMonitorFleet, ImpliesIsPerDrone) {
  const std::string line = "flying(all) implies altitude(all) >= 0.05 m";
  auto r = judge(line, kFleet, [](double, std::vector<DroneObservation>& o) {
    o[0].flying = false, o[0].position_m.z() = 0;
    o[1].flying = true, o[1].position_m.z() = 1;
    o[2].flying = true, o[2].position_m.z() = 1;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  r = judge(line, kFleet, [](double t, std::vector<DroneObservation>& o) {
    o[0].flying = true, o[0].position_m.z() = t < 1 ? 1 : 0.01;  // flying on the floor
    o[1].flying = false, o[1].position_m.z() = 0;
    o[2].flying = true, o[2].position_m.z() = 1;
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"a"});
}

TEST(ExpectationMonitorFleet, SomeDroneIsTheExplicitExistential) {
  auto one_down = [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.landed = false;
    o[1].landed = true;
  };
  auto r = judge("landed(some(all))", kFleet, one_down);
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
  EXPECT_EQ(judge("some all: landed(all)", kFleet, one_down).verdict, Verdict::Pass);
  r = judge("landed(some(all))", kFleet, [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.landed = false;
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  r = judge("not landed(some(all))", kFleet, [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.landed = true;
    o[2].landed = false;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
}

TEST(ExpectationMonitorFleet, CountingQuantifiers) {
  auto crash_after = [](std::vector<double> at) {
    return [at](double t, std::vector<DroneObservation>& o) {
      for (std::size_t i = 0; i < o.size(); ++i) o[i].crashed = t >= at[i];
    };
  };
  EXPECT_EQ(judge("at most 1 of all crashed", kFleet, crash_after({9, 1, 9})).verdict,
            Verdict::Pass);
  auto r = judge("at most 1 of all crashed", kFleet, crash_after({9, 1, 1.5}));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.worst_time_s, 1.5, 1e-9);  // when the second one crashed
  // b and c attain the value (+1, crashed) alike: the tie goes to the smaller place, b.
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
  EXPECT_EQ(judge("at least 2 of all: not crashed(all)", kFleet, crash_after({9, 1, 9})).verdict,
            Verdict::Pass);
  EXPECT_EQ(judge("at least 2 of all: not crashed(all)", kFleet, crash_after({1, 1, 9})).verdict,
            Verdict::Fail);
}

// Two fleets in one formula: every drone of each, the cross product where both occur.
TEST(ExpectationMonitorFleet, TwoFleetsInOneClause) {
  const std::vector<std::string> four = {"a", "b", "c", "d"};
  auto r = judge("(flying([a, b]) and flying([c, d])) or (landed([a, b]) and landed([c, d]))", four,
                 [](double, std::vector<DroneObservation>& o) {
                   for (auto& d : o) d.flying = true, d.landed = false;
                   o[3].flying = false, o[3].landed = true;  // d is down while a b c fly
                 });
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

TEST(ExpectationMonitorFleet, RmsNamesTheDroneAndWhenItsWorstSampleWas) {
  auto r =
      judge("rms altitude(all) <= 0.2 m", kFleet, [](double t, std::vector<DroneObservation>& o) {
        o[0].position_m.z() = 0.1;
        o[1].position_m.z() = std::abs(t - 1.25) < 1e-6 ? 5.0 : 0.2;  // one wild sample
        o[2].position_m.z() = 0.15;
      });
  EXPECT_EQ(r.verdict, Verdict::Fail);  // rms of b: sqrt((2000 * 0.04 + 25) / 2001) = 0.229 m
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
  EXPECT_NEAR(*r.worst_time_s, 1.25, 1e-9);
}

TEST(ExpectationMonitorFleet, MeanLowerBoundNamesTheLowestSample) {
  auto r =
      judge("mean altitude(all) >= 0.5 m", kFleet, [](double t, std::vector<DroneObservation>& o) {
        o[0].position_m.z() = 1;
        o[1].position_m.z() = 1;
        o[2].position_m.z() = t < 0.5 ? 0.0 : 0.4 + 0.01 * t;  // mean below 0.5, lowest early
      });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"c"});
  EXPECT_LT(*r.worst_time_s, 0.5);
}

// An aggregate is one number over its window; beside it the other comparisons are judged at
// every instant (a max with an altitude bound is not judged at the window's end only).
TEST(ExpectationMonitorFleet, AnAggregateBesideAComparisonKeepsEveryInstant) {
  auto r = judge("max speed(all) <= 3 m/s and altitude(all) <= 1.3 m", kFleet,
                 [](double t, std::vector<DroneObservation>& o) {
                   for (auto& d : o) d.position_m.z() = 1;
                   o[1].position_m.z() = t > 0.5 && t < 1 ? 1.6 : 1;  // b too high for a while
                 });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
}

// `separation(D) <= d` bounds the closest pair: some pair within d.
TEST(ExpectationMonitorFleet, SeparationIsTheClosestPairsDistance) {
  auto r = judge("separation(all) <= 2 m", kFleet, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {0.5, 0, 1};
    o[2].position_m = {3, 0, 1};
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 1.5, 1e-9);
  EXPECT_EQ(r.worst_drones, (std::vector<std::string>{"a", "b"}));
}

TEST(ExpectationMonitorFleet, SeparationAmongFlyingDrones) {
  auto r = judge("separation(all, among: flying) >= 1 m", kFleet,
                 [](double, std::vector<DroneObservation>& o) {
                   o[0].position_m = {0, 0, 0}, o[0].flying = false;  // parked beside b
                   o[1].position_m = {0.2, 0, 0.1}, o[1].flying = true;
                   o[2].position_m = {3, 0, 1}, o[2].flying = true;
                 });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(judge("separation(all) >= 1 m", kFleet,
                  [](double, std::vector<DroneObservation>& o) {
                    o[0].position_m = {0, 0, 0};
                    o[1].position_m = {0.2, 0, 0.1};
                    o[2].position_m = {3, 0, 1};
                  })
                .verdict,
            Verdict::Fail);
}

}  // namespace
}  // namespace crazysim::rt
