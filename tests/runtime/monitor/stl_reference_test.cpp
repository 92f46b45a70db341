// The reference evaluator against values worked out by hand from docs/verification.md ("What a
// verdict means"), so it is trusted on its own before it judges the monitor. The traces use dyadic
// numbers (exact in binary) so that ties are exact.
#include "tests/runtime/monitor/stl_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/runtime/monitor/stl_formula_build.h"

namespace crazysim::rt::stl_ref {
namespace {

using namespace stl_build;
using dsl::CompareOp;
using dsl::Quantifier;
using SK = dsl::SignalKind;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr dsl::SimTime kMs = 1000;

// [tick][drone] altitudes; everything else at its default.
Trace altitudes(const std::vector<std::vector<double>>& z_m) {
  Trace t(z_m.size());
  for (std::size_t k = 0; k < z_m.size(); ++k) {
    t[k].resize(z_m[k].size());
    for (std::size_t d = 0; d < z_m[k].size(); ++d) t[k][d].position_m.z() = z_m[k][d];
  }
  return t;
}

// cf1: 0.125 0.5 0.375 0.5 0.25; cf2: 0.5 0.25 0.75 0.125 0.375 (ticks 0..4).
Trace two_drones() {
  return altitudes({{0.125, 0.5}, {0.5, 0.25}, {0.375, 0.75}, {0.5, 0.125}, {0.25, 0.375}});
}

RefResult judge(const dsl::Expectation& e, const Trace& t, const ObservedVariables& obs = {},
                ReferenceReadings readings = {}) {
  static const std::vector<std::string> names = {"cf1", "cf2", "cf3", "cf4"};
  ReferenceEvaluator ev(e, t, names, obs, readings);
  return ev.evaluate();
}
RefResult judge(FormulaPtr f, const Trace& t, std::vector<dsl::DroneVariable> vars = {}) {
  return judge(expectation(std::move(f), std::move(vars)), t);
}

FormulaPtr alt(int d, CompareOp op, double c) {
  return compare(signal(SK::Altitude, drone(d)), op, c);
}
FormulaPtr alt_var(int v, CompareOp op, double c) {
  return compare(signal(SK::Altitude, var(v)), op, c);
}

void expect_value(const RefResult& r, double robustness, bool zero_holds,
                  std::optional<double> time_s, std::vector<std::string> drones) {
  if (std::isinf(robustness)) {
    EXPECT_EQ(r.robustness, robustness);
  } else {
    EXPECT_NEAR(r.robustness, robustness, 1e-12);
  }
  EXPECT_EQ(r.zero_holds, zero_holds);
  ASSERT_EQ(r.worst_time_s.has_value(), time_s.has_value());
  if (time_s) {
    EXPECT_NEAR(*r.worst_time_s, *time_s, 1e-12);
  }
  EXPECT_EQ(r.worst_drones, drones);
}

TEST(StlReference, UpperBoundIsThresholdMinusValueAtTheTick) {
  const RefResult r = judge(alt(0, CompareOp::LessEqual, 0.5), two_drones());
  expect_value(r, 0.375, true, 0.0, {"cf1"});
  EXPECT_TRUE(r.holds);
  ASSERT_TRUE(r.margin);
  EXPECT_EQ(*r.margin, 0.375);
}

TEST(StlReference, StrictComparisonAtAnExactTieFails) {
  // cf2 is at exactly 0.5 m at tick 0: (0, -) for < and >, (0, +) for <= and >=.
  const RefResult lt = judge(alt(1, CompareOp::Less, 0.5), two_drones());
  expect_value(lt, 0, false, 0.0, {"cf2"});
  EXPECT_FALSE(lt.holds);
  EXPECT_TRUE(judge(alt(1, CompareOp::LessEqual, 0.5), two_drones()).holds);
  EXPECT_FALSE(judge(alt(1, CompareOp::Greater, 0.5), two_drones()).holds);
  EXPECT_TRUE(judge(alt(1, CompareOp::GreaterEqual, 0.5), two_drones()).holds);
}

TEST(StlReference, NotNegatesBothRAndS) {
  const RefResult r = judge(not_(alt(0, CompareOp::LessEqual, 0.5)), two_drones());
  expect_value(r, -0.375, false, 0.0, {"cf1"});
  // not (x < c) at a tie: -(0, -) = (0, +), holds.
  EXPECT_TRUE(judge(not_(alt(1, CompareOp::Less, 0.5)), two_drones()).holds);
}

TEST(StlReference, AndOrImplies) {
  const auto p = alt(0, CompareOp::GreaterEqual, 0);  // (0.125, +) cf1
  const auto q = alt(1, CompareOp::GreaterEqual, 0);  // (0.5, +) cf2
  expect_value(judge(and_(p, q), two_drones()), 0.125, true, 0.0, {"cf1"});
  expect_value(judge(or_(p, q), two_drones()), 0.5, true, 0.0, {"cf2"});
  // max(-(0.125, +), (-0.125, +)) = max((-0.125, -), (-0.125, +)) = (-0.125, +): s orders.
  const RefResult r = judge(implies(p, alt(1, CompareOp::LessEqual, 0.375)), two_drones());
  expect_value(r, -0.125, true, 0.0, {"cf2"});
  EXPECT_FALSE(r.holds);
}

TEST(StlReference, AlwaysTakesTheMinimumAndTheEarliestOfEqualMinima) {
  // ticks 1..3 of 0.625 - cf1: 0.125, 0.25, 0.125: the first (tick 1) wins the tie.
  const RefResult r =
      judge(always(alt(0, CompareOp::LessEqual, 0.625), absolute(1 * kMs, 3 * kMs)), two_drones());
  expect_value(r, 0.125, true, 0.001, {"cf1"});
}

TEST(StlReference, EmptyWindowsGiveTheirDefaults) {
  // [5 ms, 6 ms] after the last tick (4): empty.
  const RefResult ev =
      judge(eventually(alt(0, CompareOp::LessEqual, 9), absolute(5 * kMs, 6 * kMs)), two_drones());
  expect_value(ev, -kInf, false, std::nullopt, {});
  EXPECT_TRUE(ev.vacuous);
  EXPECT_FALSE(ev.margin);  // infinite
  const RefResult al =
      judge(always(alt(0, CompareOp::LessEqual, -9), absolute(5 * kMs, 6 * kMs)), two_drones());
  expect_value(al, kInf, true, std::nullopt, {});
  EXPECT_TRUE(al.holds);
}

TEST(StlReference, WindowEndsAreFlooredToTicks) {
  // [1.5 ms, 3.9 ms] is ticks 1..3; cf2 - 0.5 there: -0.25, 0.25, -0.375.
  const auto p = alt(1, CompareOp::GreaterEqual, 0.5);
  expect_value(judge(eventually(p, absolute(1500, 3900)), two_drones()), 0.25, true, 0.002,
               {"cf2"});
  // [1.5 ms, 1.999 ms] is tick 1 alone.
  expect_value(judge(eventually(p, absolute(1500, 1999)), two_drones()), -0.25, true, 0.001,
               {"cf2"});
  // to_end: ticks 3..4.
  expect_value(judge(eventually(p, absolute_to_end(3 * kMs)), two_drones()), -0.125, true, 0.004,
               {"cf2"});
}

TEST(StlReference, RelativeWindowIsMeasuredFromTheJudgedTick) {
  // cf1 - 0.375: -0.25, 0.125, 0, 0.125, -0.125. Eventually within [0, 1 ms] at j = 0, 1, 2:
  // 0.125@1, 0.125@1, 0.125@3; always takes the earliest of the equal minima.
  const auto inner = eventually(alt(0, CompareOp::GreaterEqual, 0.375), relative(0, 1 * kMs));
  expect_value(judge(always(inner, absolute(0, 2 * kMs)), two_drones()), 0.125, true, 0.001,
               {"cf1"});
  // At the last tick the relative window is cut at the end: tick 4 alone, -0.125.
  expect_value(judge(always(inner, absolute(4 * kMs, 4 * kMs)), two_drones()), -0.125, true, 0.004,
               {"cf1"});
}

TEST(StlReference, UntilTakesTheBestInstantOfQWithPFromTheJudgedTick) {
  // P = cf1 >= 0.25: -0.125, 0.25, 0.125, 0.25, 0; Q = cf2 >= 0.5: 0, -0.25, 0.25, -0.375,
  // -0.125.
  const auto p = alt(0, CompareOp::GreaterEqual, 0.25);
  const auto q = alt(1, CompareOp::GreaterEqual, 0.5);
  // At k = 0 over ticks 1..4: P at tick 0 caps every j at -0.125 (attained (0, cf1)).
  expect_value(judge(until(p, q, absolute(1 * kMs, 4 * kMs)), two_drones()), -0.125, true, 0.0,
               {"cf1"});
  // At k = 1 within [0, 3 ms] (ticks 1..4): j = 2 gives min(Q2 = 0.25, P1 = 0.25, P2 = 0.125)
  // = 0.125 at (2, cf1).
  const auto at_one = always(until(p, q, relative(0, 3 * kMs)), absolute(1 * kMs, 1 * kMs));
  expect_value(judge(at_one, two_drones()), 0.125, true, 0.002, {"cf1"});
  // j < k: the stretch k..j is empty, so only Q at j counts: Q0 = (0, +) at (0, cf2).
  const auto before = always(until(p, q, absolute(0, 0)), absolute(1 * kMs, 1 * kMs));
  const RefResult r = judge(before, two_drones());
  expect_value(r, 0, true, 0.0, {"cf2"});
  EXPECT_TRUE(r.holds);
  // Empty window: (-inf, -).
  expect_value(judge(until(p, q, absolute(7 * kMs, 8 * kMs)), two_drones()), -kInf, false,
               std::nullopt, {});
}

TEST(StlReference, DwellTakesTheBestStretchOfCeilLTicksPlusOne) {
  // P = cf1 >= 0.25: -0.125, 0.25, 0.125, 0.25, 0. n = 2: stretches 0..2, 1..3, 2..4 give
  // -0.125, 0.125@2, 0@4.
  const auto p = alt(0, CompareOp::GreaterEqual, 0.25);
  expect_value(judge(dwell(p, 2 * kMs, absolute_to_end(0)), two_drones()), 0.125, true, 0.002,
               {"cf1"});
  // 1.5 ms rounds up to n = 2: the same.
  expect_value(judge(dwell(p, 1500, absolute_to_end(0)), two_drones()), 0.125, true, 0.002,
               {"cf1"});
  // n = 1 inside [0, 2 ms]: stretches 0..1, 1..2: -0.125, 0.125@2.
  expect_value(judge(dwell(p, 1 * kMs, absolute(0, 2 * kMs)), two_drones()), 0.125, true, 0.002,
               {"cf1"});
  // No stretch of 6 ticks fits in 5: (-inf, -).
  expect_value(judge(dwell(p, 5 * kMs, absolute_to_end(0)), two_drones()), -kInf, false,
               std::nullopt, {});
}

TEST(StlReference, QuantifiersOverTwoDrones) {
  // alt(d) >= 0.25 at tick 0: cf1 -0.125, cf2 0.25.
  const std::vector<dsl::DroneVariable> vars = {{{0, 1}, "cf"}};
  const auto body = alt_var(0, CompareOp::GreaterEqual, 0.25);
  const Trace t = two_drones();
  expect_value(judge(quantified(Quantifier::All, 0, body), t, vars), -0.125, true, 0.0, {"cf1"});
  expect_value(judge(quantified(Quantifier::Some, 0, body), t, vars), 0.25, true, 0.0, {"cf2"});
  expect_value(judge(quantified(Quantifier::AtLeast, 0, body, 1), t, vars), 0.25, true, 0.0,
               {"cf2"});
  expect_value(judge(quantified(Quantifier::AtLeast, 0, body, 2), t, vars), -0.125, true, 0.0,
               {"cf1"});
  // at most 0: minus the largest; at most 1: minus the second largest, -(-0.125, +).
  expect_value(judge(quantified(Quantifier::AtMost, 0, body, 0), t, vars), -0.25, false, 0.0,
               {"cf2"});
  const RefResult r = judge(quantified(Quantifier::AtMost, 0, body, 1), t, vars);
  expect_value(r, 0.125, false, 0.0, {"cf1"});
  EXPECT_TRUE(r.holds);
}

TEST(StlReference, KthLargestIsAttainedByTheFirstEqualDrone) {
  // Three drones at 0.5, 0.25, 0.5: alt >= 0.25 gives 0.25 (cf1), 0 (cf2), 0.25 (cf3). The
  // first and second largest are both 0.25, attained by cf1 (the smallest provenance).
  const Trace t = altitudes({{0.5, 0.25, 0.5}});
  const std::vector<dsl::DroneVariable> vars = {{{0, 1, 2}, "cf"}};
  const auto body = alt_var(0, CompareOp::GreaterEqual, 0.25);
  expect_value(judge(quantified(Quantifier::AtLeast, 0, body, 1), t, vars), 0.25, true, 0.0,
               {"cf1"});
  expect_value(judge(quantified(Quantifier::AtLeast, 0, body, 2), t, vars), 0.25, true, 0.0,
               {"cf1"});
  expect_value(judge(quantified(Quantifier::AtLeast, 0, body, 3), t, vars), 0, true, 0.0, {"cf2"});
}

TEST(StlReference, QuantifiedDronesEachTakeTheirOwnInstant) {
  // all cf: eventually alt(cf) >= 0.75 (whole run): cf1 peaks at 0.5 (tick 1), cf2 at 0.75
  // (tick 2): min(-0.25@1 cf1, 0@2 cf2).
  const std::vector<dsl::DroneVariable> vars = {{{0, 1}, "cf"}};
  const auto f =
      quantified(Quantifier::All, 0,
                 eventually(alt_var(0, CompareOp::GreaterEqual, 0.75), absolute_to_end(0)));
  expect_value(judge(f, two_drones(), vars), -0.25, true, 0.001, {"cf1"});
}

TEST(StlReference, NoValueIsTheWorstForTheVerdictByPolarity) {
  // tracking_error without a reference has no value.
  const Trace t = two_drones();
  const auto te = compare(signal(SK::TrackingError, drone(0)), CompareOp::LessEqual, 1);
  RefResult r = judge(te, t);
  expect_value(r, -kInf, false, 0.0, {"cf1"});
  EXPECT_TRUE(r.no_value);
  // Under not the atom is (+inf, +), so `not` still fails.
  r = judge(not_(te), t);
  expect_value(r, -kInf, false, 0.0, {"cf1"});
  EXPECT_TRUE(r.no_value);
  // The left side of implies counts one negation: -(+inf, +) loses to the right side.
  r = judge(implies(te, alt(0, CompareOp::GreaterEqual, 0.25)), t);
  expect_value(r, -0.125, true, 0.0, {"cf1"});
  EXPECT_FALSE(r.no_value);
  // or: the other side decides.
  EXPECT_TRUE(judge(or_(te, alt(0, CompareOp::GreaterEqual, 0)), t).holds);
  // The body of at most K counts one: at most 0 of cf1 is -(+inf, +).
  const std::vector<dsl::DroneVariable> vars = {{{0}, "cf1"}};
  const auto te_var = compare(signal(SK::TrackingError, var(0)), CompareOp::LessEqual, 1);
  r = judge(quantified(Quantifier::AtMost, 0, te_var, 0), t, vars);
  expect_value(r, -kInf, false, 0.0, {"cf1"});
  EXPECT_TRUE(r.no_value);
  // With a reference it has a value: |(0, 0, 0.125) - (0, 0, 1)| = 0.875.
  Trace with_ref = t;
  with_ref[0][0].has_reference = true;
  with_ref[0][0].reference_m = Eigen::Vector3d(0, 0, 1);
  expect_value(judge(te, with_ref), 0.125, true, 0.0, {"cf1"});
}

TEST(StlReference, AggregatesAreOneNumberOverTheirWindow) {
  // cf1: 0.125 0.5 0.375 0.5 0.25 over the whole run.
  const Trace t = two_drones();
  const auto agg = [](dsl::Aggregate a, CompareOp op, double c,
                      dsl::Window w = absolute_to_end(0)) {
    return compare(signal(SK::Altitude, drone(0)), op, c, "m", a, w);
  };
  // max: the first tick of the largest sample (tick 1 of ticks 1 and 3).
  expect_value(judge(agg(dsl::Aggregate::Max, CompareOp::LessEqual, 0.75), t), 0.25, true, 0.001,
               {"cf1"});
  expect_value(judge(agg(dsl::Aggregate::Min, CompareOp::GreaterEqual, 0), t), 0.125, true, 0.0,
               {"cf1"});
  // mean 1.75 / 5 = 0.35: attained at the largest sample for <=, the smallest for >=.
  expect_value(judge(agg(dsl::Aggregate::Mean, CompareOp::LessEqual, 0.5), t), 0.5 - 0.35, true,
               0.001, {"cf1"});
  expect_value(judge(agg(dsl::Aggregate::Mean, CompareOp::GreaterEqual, 0), t), 0.35, true, 0.0,
               {"cf1"});
  // rms sqrt(0.71875 / 5), strict: s = -.
  expect_value(judge(agg(dsl::Aggregate::Rms, CompareOp::Less, 1), t), 1 - std::sqrt(0.14375),
               false, 0.001, {"cf1"});
  // Over [1 ms, 2 ms]: mean 0.4375, the same at every tick of an always.
  const auto windowed =
      agg(dsl::Aggregate::Mean, CompareOp::LessEqual, 0.5, absolute(kMs, 2 * kMs));
  expect_value(judge(always(windowed, absolute_to_end(0)), t), 0.0625, true, 0.001, {"cf1"});
}

TEST(StlReference, AggregatesSkipTicksWithoutValueAndHaveNoneWithoutSamples) {
  // acceleration: NaN at tick 0, then |(3, 4, 0)| = 5 and |(0, 0, 1)| = 1.
  Trace t = altitudes({{0}, {0}, {0}});
  t[1][0].acceleration_mps2 = Eigen::Vector3d(3, 4, 0);
  t[2][0].acceleration_mps2 = Eigen::Vector3d(0, 0, 1);
  const auto mean = compare(signal(SK::Acceleration, drone(0)), CompareOp::LessEqual, 4, "m/s^2",
                            dsl::Aggregate::Mean);
  expect_value(judge(mean, t), 1, true, 0.001, {"cf1"});
  // Only tick 0 (no value): the aggregate has no value.
  const auto none = compare(signal(SK::Acceleration, drone(0)), CompareOp::LessEqual, 4, "m/s^2",
                            dsl::Aggregate::Max, absolute(0, 0));
  const RefResult r = judge(none, t);
  EXPECT_EQ(r.robustness, -kInf);
  EXPECT_TRUE(r.no_value);
}

TEST(StlReference, SeparationIsTheClosestPairAndInfiniteWithFewerThanTwo) {
  Trace t(1, std::vector<DroneObservation>(3));
  t[0][1].position_m = Eigen::Vector3d(3, 4, 0);
  t[0][2].position_m = Eigen::Vector3d(0, 0, 2);
  const dsl::DroneSet all = {0, 1, 2};
  // Pairs: (cf1, cf2) 5, (cf1, cf3) 2, (cf2, cf3) sqrt 29.
  expect_value(judge(compare(set_signal(SK::Separation, all), CompareOp::GreaterEqual, 1), t), 1,
               true, 0.0, {"cf1", "cf3"});
  // Horizontal: 5, 0, 5.
  expect_value(
      judge(compare(set_signal(SK::HorizontalSeparation, all), CompareOp::GreaterEqual, 1), t), -1,
      true, 0.0, {"cf1", "cf3"});
  // Vertical: 0, 2, 2: the first pair.
  expect_value(
      judge(compare(set_signal(SK::VerticalSeparation, all), CompareOp::GreaterEqual, 1), t), -1,
      true, 0.0, {"cf1", "cf2"});
  // Among the flying: cf2 and cf3 fly, sqrt 29.
  t[0][1].flying = t[0][2].flying = true;
  expect_value(judge(compare(set_signal(SK::Separation, all, true), CompareOp::LessEqual, 6), t),
               6 - std::sqrt(29.0), true, 0.0, {"cf2", "cf3"});
  // One flyer: +inf without drones.
  t[0][2].flying = false;
  expect_value(judge(compare(set_signal(SK::Separation, all, true), CompareOp::GreaterEqual, 1), t),
               kInf, true, 0.0, {});
  // distance(cf2, cf1): attained by the drones as written.
  dsl::Signal d = signal(SK::Distance, drone(1));
  d.other = drone(0);
  expect_value(judge(compare(d, CompareOp::LessEqual, 6), t), 1, true, 0.0, {"cf2", "cf1"});
}

TEST(StlReference, TrueFalseSignalsAreOneOrMinusOne) {
  Trace t = altitudes({{0, 0}});
  t[0][0].landed = false;
  t[0][0].flying = true;
  expect_value(judge(boolean(signal(SK::Flying, drone(0))), t), 1, true, 0.0, {"cf1"});
  expect_value(judge(boolean(signal(SK::Landed, drone(0))), t), -1, true, 0.0, {"cf1"});
  expect_value(judge(boolean(signal(SK::Landed, drone(1))), t), 1, true, 0.0, {"cf2"});
  expect_value(judge(boolean(signal(SK::Crashed, drone(1))), t), -1, true, 0.0, {"cf2"});
  EXPECT_FALSE(judge(boolean(signal(SK::Crashed, drone(1))), t).margin);  // no unit
}

TEST(StlReference, InsideAndOutsideAreSignedDistancesToTheBox) {
  dsl::Box box{{0, 0, 0}, {1, 1, 1}};
  const auto in = [&](int d) {
    dsl::Signal s = signal(SK::Inside, drone(d));
    s.box = box;
    return boolean(s);
  };
  const auto out = [&](int d) {
    dsl::Signal s = signal(SK::Outside, drone(d));
    s.box = box;
    return boolean(s);
  };
  Trace t(1, std::vector<DroneObservation>(3));
  t[0][0].position_m = Eigen::Vector3d(0.25, 0.5, 0.5);  // 0.25 from the x = 0 face
  t[0][1].position_m = Eigen::Vector3d(2, 0.5, 3);       // sqrt(1 + 4) outside
  t[0][2].position_m = Eigen::Vector3d(1, 0.5, 0.5);     // on the surface
  expect_value(judge(in(0), t), 0.25, true, 0.0, {"cf1"});
  expect_value(judge(out(0), t), -0.25, false, 0.0, {"cf1"});
  expect_value(judge(in(1), t), -std::sqrt(5.0), true, 0.0, {"cf2"});
  expect_value(judge(out(1), t), std::sqrt(5.0), false, 0.0, {"cf2"});
  EXPECT_TRUE(judge(in(2), t).holds);
  EXPECT_FALSE(judge(out(2), t).holds);
  ASSERT_TRUE(judge(in(0), t).margin);  // inside has the unit m
}

TEST(StlReference, AnchoredWindowStartsAtTheFirstTickTheEventHolds) {
  Trace t = two_drones();
  for (long k = 2; k <= 4; ++k) t[k][1].crashed = true;
  const auto crashed = boolean(signal(SK::Crashed, drone(1)));
  // After the crash (tick 2): 0.5 - cf1 over ticks 2..4 = 0.125, 0, 0.25.
  const auto p = alt(0, CompareOp::LessEqual, 0.5);
  expect_value(judge(always(p, anchored(0, 0, true), crashed), t), 0, true, 0.003, {"cf1"});
  // within 1 ms .. 1 ms after: tick 3 alone.
  expect_value(judge(eventually(p, anchored(kMs, kMs), crashed), t), 0, true, 0.003, {"cf1"});
  // Never crashes: the window is empty.
  const RefResult r = judge(always(p, anchored(0, 0, true), crashed), two_drones());
  expect_value(r, kInf, true, std::nullopt, {});
  EXPECT_TRUE(r.vacuous);
}

TEST(StlReference, FirmwareVariablesReadTheirSlot) {
  Trace t = altitudes({{0}});
  t[0][0].values = {7, DroneObservation::kNoValue};
  const ObservedVariables obs = {{"pm.vbat", false}, {"stabilizer.controller", true}};
  dsl::Signal log = signal(SK::Log, drone(0));
  log.name = "pm.vbat";
  expect_value(judge(expectation(compare(log, CompareOp::LessEqual, 8, "")), t, obs), 1, true, 0.0,
               {"cf1"});
  dsl::Signal param = signal(SK::Param, drone(0));
  param.name = "stabilizer.controller";
  EXPECT_TRUE(judge(expectation(compare(param, CompareOp::LessEqual, 8, "")), t, obs).no_value);
}

// The other readings of the draft's open points (ReferenceReadings).
TEST(StlReference, EmptyWindowDefaultsRankAtNoInstantOrAtTheJudgedTick) {
  // Ticks 0..2; eventually over j = 0..2 of (eventually touchdown_speed <= 1 within t+1 ms):
  // j = 0, 1 give the no-value (-inf, -) at ticks 1, 2; j = 2 an empty window's (-inf, -).
  const Trace t = altitudes({{0}, {0}, {0}});
  const auto ts = compare(signal(SK::TouchdownSpeed, drone(0)), CompareOp::LessEqual, 1, "m/s");
  const auto f = expectation(eventually(eventually(ts, relative(kMs, kMs)), absolute(0, 2 * kMs)));
  // The semantics: the empty window's value is attained at the tick judged, (2, -, -), and
  // loses the tie to (1, cf1).
  RefResult r = judge(f, t);
  expect_value(r, -kInf, false, 0.001, {"cf1"});
  EXPECT_TRUE(r.no_value);
  ReferenceReadings no_instant;  // the other reading: no instant, counted as -1, wins the tie
  no_instant.empty_window_at_judged_tick = false;
  r = judge(f, t, {}, no_instant);
  expect_value(r, -kInf, false, std::nullopt, {});
  EXPECT_TRUE(r.vacuous);
}

TEST(StlReference, AggregateWithoutSamplesIsAtTheJudgedTickOrTheWindowStart) {
  const Trace t = altitudes({{0}, {0}, {0}});
  const auto f = expectation(compare(signal(SK::TouchdownSpeed, drone(0)), CompareOp::LessEqual, 1,
                                     "m/s", dsl::Aggregate::Mean, absolute(kMs, 2 * kMs)));
  expect_value(judge(f, t), -kInf, false, 0.0, {"cf1"});
  ReferenceReadings at_start;
  at_start.empty_aggregate_at_window_start = true;
  expect_value(judge(f, t, {}, at_start), -kInf, false, 0.001, {"cf1"});
}

TEST(StlReference, AnchorUnderNegationTakesTheNoValueRuleByPolarityOrOnItsOwn) {
  // cf1 at 0.75, 0.25, 0.5; tracking_error(cf1) has no value at ticks 0, 1, then 0.25.
  Trace t = altitudes({{0.75}, {0.25}, {0.5}});
  t[2][0].has_reference = true;
  t[2][0].reference_m = Eigen::Vector3d(0, 0, 0.25);
  const auto te = compare(signal(SK::TrackingError, drone(0)), CompareOp::Less, 1);
  const auto f =
      expectation(not_(always(alt(0, CompareOp::LessEqual, 0.625), anchored(0, 0, true), te)));
  // The semantics: the anchor is judged on its own, a missing value does not hold, so it
  // first holds at tick 2.
  expect_value(judge(f, t), -0.125, false, 0.002, {"cf1"});
  // The other reading: under `not` the anchor's no-value atom is (+inf, +): it holds at
  // tick 0, the window is ticks 0..2 and always gives 0.625 - 0.75 at tick 0.
  ReferenceReadings by_polarity;
  by_polarity.anchor_judged_on_its_own = false;
  expect_value(judge(f, t, {}, by_polarity), 0.125, false, 0.0, {"cf1"});
}

TEST(StlReference, MarginCountsAnchorsOrNot) {
  Trace t = two_drones();
  t[1][0].flying = true;
  const auto f = expectation(always(alt(0, CompareOp::LessEqual, 1), anchored(0, 0, true),
                                    boolean(signal(SK::Flying, drone(0)))));
  // The semantics: an anchor chooses the window, not the value: its atoms give no unit.
  ASSERT_TRUE(judge(f, t).margin);
  EXPECT_EQ(*judge(f, t).margin, 0.5);
  ReferenceReadings with;  // the other reading: the true/false anchor takes the margin away
  with.margin_without_anchors = false;
  EXPECT_FALSE(judge(f, t, {}, with).margin);
}

}  // namespace
}  // namespace crazysim::rt::stl_ref
