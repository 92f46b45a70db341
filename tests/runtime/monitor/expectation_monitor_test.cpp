#include "runtime/monitor/expectation_monitor.h"

#include <gtest/gtest.h>

namespace crazysim::rt {
namespace {

using dsl::kUsPerSecond;

dsl::PredicatePtr compare(dsl::SignalKind k, dsl::CompareOp op, double threshold,
                          dsl::DroneSet drones, dsl::Aggregate agg = dsl::Aggregate::None) {
  auto p = std::make_shared<dsl::Predicate>();
  p->kind = dsl::Predicate::Kind::Compare;
  p->signal.kind = k;
  p->signal.drones = std::move(drones);
  p->op = op;
  p->threshold = threshold;
  p->unit = "m";
  p->aggregate = agg;
  return p;
}

// Feeds altitudes z(t) for one drone at 1 kHz over [0, 2 s].
ExpectationResult fly(const dsl::Expectation& e, double (*z)(double),
                      const std::vector<std::string>& names = {"cf1"}) {
  ExpectationMonitor m(e, 2 * kUsPerSecond, names);
  std::vector<DroneObservation> obs(names.size());
  for (dsl::SimTime t = 0; t <= 2 * kUsPerSecond; t += 1000) {
    for (auto& o : obs) o.position_m.z() = z(dsl::time_to_seconds(t));
    m.observe(t, obs);
  }
  return m.result();
}

TEST(ExpectationMonitor, AlwaysMarginIsTheWorstDistanceToTheThreshold) {
  dsl::Expectation e;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::LessEqual, 1.2, {0});
  auto r = fly(e, [](double t) { return 0.5 * t; });  // peaks at 1.0 m at t = 2 s
  EXPECT_EQ(r.verdict, Verdict::Pass);
  ASSERT_TRUE(r.margin);
  EXPECT_NEAR(*r.margin, 0.2, 1e-9);
  EXPECT_NEAR(*r.worst_time_s, 2.0, 1e-9);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"cf1"});
}

TEST(ExpectationMonitor, AlwaysFailsWithNegativeMargin) {
  dsl::Expectation e;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::LessEqual, 0.8, {0});
  auto r = fly(e, [](double t) { return 0.5 * t; });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.margin, -0.2, 1e-9);
}

TEST(ExpectationMonitor, EventuallyTakesTheBestInstantInItsWindow) {
  dsl::Expectation e;
  e.temporal = dsl::Temporal::Eventually;
  e.to = kUsPerSecond;  // by 1 s
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::GreaterEqual, 0.4, {0});
  auto r = fly(e, [](double t) { return 0.5 * t; });  // 0.5 m at 1 s
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 0.1, 1e-9);
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::GreaterEqual, 0.6, {0});
  r = fly(e, [](double t) { return 0.5 * t; });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.margin, -0.1, 1e-9);
}

TEST(ExpectationMonitor, DuringIgnoresSamplesOutsideTheWindow) {
  dsl::Expectation e;
  e.from = kUsPerSecond;
  e.to = 2 * kUsPerSecond;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::GreaterEqual, 0.5, {0});
  auto r = fly(e, [](double t) { return 0.5 * t; });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 0.0, 1e-9);
}

TEST(ExpectationMonitor, RmsIsJudgedOverTheWholeWindow) {
  dsl::Expectation e;
  e.predicate =
      compare(dsl::SignalKind::Altitude, dsl::CompareOp::LessEqual, 0.5, {0}, dsl::Aggregate::Rms);
  auto r = fly(e, [](double) { return 0.3; });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_NEAR(*r.margin, 0.2, 1e-9);
}

TEST(ExpectationMonitor, MustFailGivesXFailWhenItFails) {
  dsl::Expectation e;
  e.must_fail = true;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::LessEqual, 0.1, {0});
  EXPECT_EQ(fly(e, [](double t) { return t; }).verdict, Verdict::XFail);
  EXPECT_EQ(fly(e, [](double) { return 0.0; }).verdict, Verdict::Fail);
}

// tracking_error without a reference has no value: an expectation never judged fails with
// a note, also when it is marked `fails` (nothing was shown to fail).
TEST(ExpectationMonitor, NeverJudgedFailsWithANote) {
  for (bool must_fail : {false, true}) {
    dsl::Expectation e;
    e.must_fail = must_fail;
    e.predicate = compare(dsl::SignalKind::TrackingError, dsl::CompareOp::LessEqual, 0.1, {0});
    const ExpectationResult r = fly(e, [](double) { return 1.0; });  // has_reference false
    EXPECT_EQ(r.verdict, Verdict::Fail);
    EXPECT_FALSE(r.margin);
    EXPECT_NE(r.note.find("never judged"), std::string::npos) << r.note;
    EXPECT_NE(r.note.find("tracking_error"), std::string::npos) << r.note;
  }
}

// `eventually` that holds at its window's first instant needed nothing to happen: noted.
TEST(ExpectationMonitor, EventuallyHeldFromTheStartIsNoted) {
  dsl::Expectation e;
  e.temporal = dsl::Temporal::Eventually;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::LessEqual, 0.05, {0});
  const ExpectationResult on_floor = fly(e, [](double t) { return t < 1 ? 0.0 : 1.0; });
  EXPECT_EQ(on_floor.verdict, Verdict::Pass);
  EXPECT_NE(on_floor.note.find("first instant"), std::string::npos) << on_floor.note;
  const ExpectationResult comes_down = fly(e, [](double t) { return t < 1 ? 1.0 : 0.0; });
  EXPECT_EQ(comes_down.verdict, Verdict::Pass);
  EXPECT_TRUE(comes_down.note.empty()) << comes_down.note;
}

TEST(ExpectationMonitor, SeparationNamesTheClosestPair) {
  dsl::Expectation e;
  e.predicate = compare(dsl::SignalKind::Separation, dsl::CompareOp::GreaterEqual, 0.3, {0, 1, 2});
  ExpectationMonitor m(e, kUsPerSecond, {"a", "b", "c"});
  std::vector<DroneObservation> obs(3);
  obs[0].position_m = {0, 0, 1};
  obs[1].position_m = {1, 0, 1};
  obs[2].position_m = {1.25, 0, 1};
  m.observe(0, obs);
  auto r = m.result();
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.margin, -0.05, 1e-9);
  EXPECT_EQ(r.worst_drones, (std::vector<std::string>{"b", "c"}));
}

TEST(ExpectationMonitor, BooleanCombinationHasNoMargin) {
  auto landed = std::make_shared<dsl::Predicate>();
  landed->kind = dsl::Predicate::Kind::Bool;
  landed->signal.kind = dsl::SignalKind::Landed;
  landed->signal.drones = {0};
  auto notp = std::make_shared<dsl::Predicate>();
  notp->kind = dsl::Predicate::Kind::Not;
  notp->children = {landed};
  dsl::Expectation e;
  e.temporal = dsl::Temporal::Eventually;
  e.predicate = notp;
  ExpectationMonitor m(e, kUsPerSecond, {"cf1"});
  std::vector<DroneObservation> obs(1);
  m.observe(0, obs);
  EXPECT_EQ(m.result().verdict, Verdict::Fail);  // landed the whole time
  obs[0].landed = false;
  m.observe(1000, obs);
  auto r = m.result();
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_FALSE(r.margin);
}

// --- fleets: judged per drone, "for every drone" outermost -----------------------------

dsl::PredicatePtr boolean(dsl::SignalKind k, dsl::DroneSet drones,
                          dsl::Quantifier q = dsl::Quantifier::Every) {
  auto p = std::make_shared<dsl::Predicate>();
  p->kind = dsl::Predicate::Kind::Bool;
  p->signal.kind = k;
  p->signal.drones = std::move(drones);
  p->signal.quantifier = q;
  return p;
}

dsl::PredicatePtr node(dsl::Predicate::Kind k, std::vector<dsl::PredicatePtr> children) {
  auto p = std::make_shared<dsl::Predicate>();
  p->kind = k;
  p->children = std::move(children);
  return p;
}

dsl::PredicatePtr box_signal(dsl::SignalKind k, dsl::DroneSet drones, dsl::Box b) {
  auto p = std::make_shared<dsl::Predicate>(*boolean(k, std::move(drones)));
  p->signal.box = b;
  return p;
}

// Runs e over three drones "a", "b", "c" for 2 s at 1 kHz; `set` fills the observations.
template <typename F>
ExpectationResult fleet(const dsl::Expectation& e, F set) {
  const std::vector<std::string> names = {"a", "b", "c"};
  ExpectationMonitor m(e, 2 * kUsPerSecond, names);
  EXPECT_EQ(m.problem(), "");
  std::vector<DroneObservation> obs(names.size());
  for (dsl::SimTime t = 0; t <= 2 * kUsPerSecond; t += 1000) {
    set(dsl::time_to_seconds(t), obs);
    m.observe(t, obs);
  }
  return m.result();
}

TEST(ExpectationMonitorFleet, NotCrashedMeansNoDroneCrashed) {
  dsl::Expectation e;
  e.predicate = node(dsl::Predicate::Kind::Not, {boolean(dsl::SignalKind::Crashed, {0, 1, 2})});
  for (int culprit : {0, 2}) {
    auto r = fleet(e, [&](double t, std::vector<DroneObservation>& o) {
      for (auto& d : o) d.crashed = false;
      o[culprit].crashed = t >= 1.0;
    });
    EXPECT_EQ(r.verdict, Verdict::Fail);
    EXPECT_EQ(r.worst_drones, std::vector<std::string>{culprit == 0 ? "a" : "c"});
    EXPECT_NEAR(*r.worst_time_s, 1.0, 1e-9);
  }
  auto r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.crashed = false;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
}

TEST(ExpectationMonitorFleet, NotInsideIsNoDroneInsideWithTheDepthAsMargin) {
  const dsl::Box keep_out{{1, 1, 0}, {2, 2, 2}};
  dsl::Expectation e;
  e.predicate =
      node(dsl::Predicate::Kind::Not, {box_signal(dsl::SignalKind::Inside, {0, 1, 2}, keep_out)});
  auto r = fleet(e, [](double t, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {-1, 0, 1};
    o[2].position_m = {t < 1 ? 0.0 : 1.2, 1.5, 1};  // 0.2 m deep in the box after 1 s
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"c"});
  ASSERT_TRUE(r.margin);
  EXPECT_EQ(r.unit, "m");
  EXPECT_NEAR(*r.margin, -0.2, 1e-9);
  // outside(...) is the same promise with the same margin.
  e.predicate = box_signal(dsl::SignalKind::Outside, {0, 1, 2}, keep_out);
  auto r2 = fleet(e, [](double t, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {-1, 0, 1};
    o[2].position_m = {t < 1 ? 0.0 : 1.2, 1.5, 1};
  });
  EXPECT_EQ(r2.verdict, Verdict::Fail);
  EXPECT_NEAR(*r2.margin, -0.2, 1e-9);
  // Outside the box by 0.5 m at the closest: the margin says how far.
  auto r3 = fleet(e, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m = {0.5, 1.5, 1};
    o[1].position_m = {-1, 0, 1};
    o[2].position_m = {3, 3, 3};
  });
  EXPECT_EQ(r3.verdict, Verdict::Pass);
  EXPECT_NEAR(*r3.margin, 0.5, 1e-9);
  EXPECT_EQ(r3.worst_drones, std::vector<std::string>{"a"});
}

// `eventually` is per drone: each must reach 1 m at some instant, not all at once.
TEST(ExpectationMonitorFleet, EventuallyIsJudgedForEachDroneOnItsOwn) {
  dsl::Expectation e;
  e.temporal = dsl::Temporal::Eventually;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::GreaterEqual, 1.0, {0, 1, 2});
  auto up_in_turn = [](double t, std::vector<DroneObservation>& o) {
    for (int i = 0; i < 3; ++i) o[i].position_m.z() = std::abs(t - 0.5 * (i + 1)) < 0.1 ? 1.2 : 0;
  };
  EXPECT_EQ(fleet(e, up_in_turn).verdict, Verdict::Pass);
  auto b_stays = [](double t, std::vector<DroneObservation>& o) {
    for (int i = 0; i < 3; ++i) o[i].position_m.z() = std::abs(t - 0.5 * (i + 1)) < 0.1 ? 1.2 : 0;
    o[1].position_m.z() = 0.9;
  };
  auto r = fleet(e, b_stays);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
  EXPECT_NEAR(*r.margin, -0.1, 1e-9);
}

// `or` takes each drone's own values: a low drone that landed keeps `altitude > 1 or landed`.
TEST(ExpectationMonitorFleet, OrIsPerDrone) {
  dsl::Expectation e;
  e.predicate = node(dsl::Predicate::Kind::Or,
                     {compare(dsl::SignalKind::Altitude, dsl::CompareOp::Greater, 1.0, {0, 1, 2}),
                      boolean(dsl::SignalKind::Landed, {0, 1, 2})});
  auto r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m.z() = 0, o[0].landed = true;
    o[1].position_m.z() = 1.5, o[1].landed = false;
    o[2].position_m.z() = 1.5, o[2].landed = false;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m.z() = 0, o[0].landed = true;
    o[1].position_m.z() = 1.5, o[1].landed = false;
    o[2].position_m.z() = 0.5, o[2].landed = false;  // neither high nor down
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"c"});
}

TEST(ExpectationMonitorFleet, ImpliesIsPerDrone) {
  dsl::Expectation e;  // flying(cf) implies altitude(cf) >= 0.05 m
  e.predicate =
      node(dsl::Predicate::Kind::Implies,
           {boolean(dsl::SignalKind::Flying, {0, 1, 2}),
            compare(dsl::SignalKind::Altitude, dsl::CompareOp::GreaterEqual, 0.05, {0, 1, 2})});
  auto r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    o[0].flying = false, o[0].position_m.z() = 0;
    o[1].flying = true, o[1].position_m.z() = 1;
    o[2].flying = true, o[2].position_m.z() = 1;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  r = fleet(e, [](double t, std::vector<DroneObservation>& o) {
    o[0].flying = true, o[0].position_m.z() = t < 1 ? 1 : 0.01;  // flying on the floor
    o[1].flying = false, o[1].position_m.z() = 0;
    o[2].flying = true, o[2].position_m.z() = 1;
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"a"});
}

TEST(ExpectationMonitorFleet, SomeDroneIsTheExplicitExistential) {
  dsl::Expectation e;
  e.predicate = boolean(dsl::SignalKind::Landed, {0, 1, 2}, dsl::Quantifier::Some);
  auto r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.landed = false;
    o[1].landed = true;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
  r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.landed = false;
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  // not landed(some(cf)): some drone is not down.
  e.predicate = node(dsl::Predicate::Kind::Not, {e.predicate});
  r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    for (auto& d : o) d.landed = true;
    o[2].landed = false;
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);
}

// Two fleets meet where one value per drone of each would be needed at once: refused.
TEST(ExpectationMonitorFleet, TwoFleetsInOneNodeAreRefused) {
  auto both = [](dsl::SignalKind k) {
    return node(dsl::Predicate::Kind::And, {boolean(k, {0, 1}), boolean(k, {2, 3})});
  };
  dsl::Expectation e;
  e.predicate = node(dsl::Predicate::Kind::Or,
                     {both(dsl::SignalKind::Flying), both(dsl::SignalKind::Landed)});
  ExpectationMonitor m(e, kUsPerSecond, {"a", "b", "c", "d"});
  EXPECT_NE(m.problem(), "");
  EXPECT_EQ(m.result().verdict, Verdict::Error);
  // Two fleets that each appear once are independent: judged.
  e.predicate = both(dsl::SignalKind::Flying);
  ExpectationMonitor ok(e, kUsPerSecond, {"a", "b", "c", "d"});
  EXPECT_EQ(ok.problem(), "");
}

TEST(ExpectationMonitorFleet, RmsNamesTheDroneAndWhenItsWorstSampleWas) {
  dsl::Expectation e;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::LessEqual, 0.2, {0, 1, 2},
                        dsl::Aggregate::Rms);
  auto r = fleet(e, [](double t, std::vector<DroneObservation>& o) {
    o[0].position_m.z() = 0.1;
    o[1].position_m.z() = std::abs(t - 1.25) < 1e-6 ? 5.0 : 0.2;  // one wild sample
    o[2].position_m.z() = 0.15;
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);  // rms of b: sqrt((2000 * 0.04 + 25) / 2001) = 0.229 m
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"b"});
  EXPECT_NEAR(*r.worst_time_s, 1.25, 1e-9);
}

TEST(ExpectationMonitorFleet, MeanLowerBoundNamesTheLowestSample) {
  dsl::Expectation e;
  e.predicate = compare(dsl::SignalKind::Altitude, dsl::CompareOp::GreaterEqual, 0.5, {0, 1, 2},
                        dsl::Aggregate::Mean);
  auto r = fleet(e, [](double t, std::vector<DroneObservation>& o) {
    o[0].position_m.z() = 1;
    o[1].position_m.z() = 1;
    o[2].position_m.z() = t < 0.5 ? 0.0 : 0.4 + 0.01 * t;  // mean below 0.5, lowest early
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.worst_drones, std::vector<std::string>{"c"});
  EXPECT_LT(*r.worst_time_s, 0.5);
}

// `separation(D) <= d` asks every pair to be close: its worst pair is the farthest.
TEST(ExpectationMonitorFleet, SeparationUpperBoundIsTheFarthestPair) {
  dsl::Expectation e;
  e.predicate = compare(dsl::SignalKind::Separation, dsl::CompareOp::LessEqual, 2.0, {0, 1, 2});
  auto r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {0.5, 0, 1};
    o[2].position_m = {3, 0, 1};
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(*r.margin, -1.0, 1e-9);
  EXPECT_EQ(r.worst_drones, (std::vector<std::string>{"a", "c"}));
}

// Two mentions of one fleet's separation are the same pair: each pair is close or far.
TEST(ExpectationMonitorFleet, SeparationMentionedTwiceIsPerPair) {
  dsl::Expectation e;
  e.predicate =
      node(dsl::Predicate::Kind::Or,
           {compare(dsl::SignalKind::Separation, dsl::CompareOp::Less, 0.1, {0, 1, 2}),
            compare(dsl::SignalKind::Separation, dsl::CompareOp::Greater, 1.0, {0, 1, 2})});
  auto r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {0.05, 0, 1};
    o[2].position_m = {3, 0, 1};
  });
  EXPECT_EQ(r.verdict, Verdict::Pass);  // a-b close, a-c and b-c far
  r = fleet(e, [](double, std::vector<DroneObservation>& o) {
    o[0].position_m = {0, 0, 1};
    o[1].position_m = {0.05, 0, 1};
    o[2].position_m = {0.5, 0, 1};
  });
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

}  // namespace
}  // namespace crazysim::rt
