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

}  // namespace
}  // namespace crazysim::rt
