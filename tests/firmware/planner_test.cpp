#include "firmware/planner.h"

#include <gtest/gtest.h>

#include "firmware/pptraj.h"

namespace crazysim::fw {
namespace {

void expect_vec(Vec3 a, Vec3 b, float tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(SeventhOrder, BoundaryConditionsBothEnds) {
  Poly4d piece;
  const Vec3 p0{0.1f, -0.2f, 0.3f}, v0{0.5f, 0.0f, -0.1f}, a0{0.2f, 0.1f, 0.0f};
  const Vec3 p1{1.0f, 0.5f, 1.0f}, v1{0.0f, 0.3f, 0.0f}, a1{0.0f, 0.0f, 0.1f};
  plan_7th_order_no_jerk(&piece, 2.0f, p0, 0.1f, v0, 0.2f, a0, p1, 1.0f, v1, -0.1f, a1);
  const TrajEval s = poly4d_eval(piece, 0.0f);
  const TrajEval e = poly4d_eval(piece, 2.0f);
  expect_vec(s.pos, p0, 1e-5f, "p0");
  expect_vec(s.vel, v0, 1e-5f, "v0");
  expect_vec(s.acc, a0, 1e-5f, "a0");
  expect_vec(s.jerk, {}, 1e-4f, "j0");
  expect_vec(e.pos, p1, 1e-4f, "p1");
  expect_vec(e.vel, v1, 1e-4f, "v1");
  expect_vec(e.acc, a1, 1e-3f, "a1");
  expect_vec(e.jerk, {}, 1e-3f, "j1");
  EXPECT_NEAR(s.yaw, 0.1f, 1e-6);
  EXPECT_NEAR(s.dyaw, 0.2f, 1e-6);
  EXPECT_NEAR(e.yaw, 1.0f, 1e-4);
  EXPECT_NEAR(e.dyaw, -0.1f, 1e-4);
}

TEST(SeventhOrder, DerivativesMatchFiniteDifferences) {
  Poly4d piece;
  plan_7th_order_no_jerk(&piece, 3.0f, {}, 0, {}, 0, {}, {1, 2, 3}, 0.5f, {}, 0, {});
  const float t = 1.3f, h = 1e-3f;
  const TrajEval a = poly4d_eval(piece, t - h), b = poly4d_eval(piece, t + h),
                 m = poly4d_eval(piece, t);
  EXPECT_NEAR((b.pos.z - a.pos.z) / (2 * h), m.vel.z, 1e-2);
  EXPECT_NEAR((b.vel.x - a.vel.x) / (2 * h), m.acc.x, 1e-2);
  EXPECT_NEAR((b.acc.y - a.acc.y) / (2 * h), m.jerk.y, 2e-2);
}

TEST(PlannerStates, LandFromIdleAfterAHandOver) {
  Planner p;
  p.init();
  EXPECT_EQ(p.land({0, 0, 0.8f}, 0, 0.0f, 0, 2.0f, 5.0f), 0);
  EXPECT_EQ(p.state(), TrajectoryState::Landing);
  EXPECT_NEAR(p.current_goal(5.0f).pos.z, 0.8f, 1e-6);
  EXPECT_NEAR(p.current_goal(7.0f).pos.z, 0.0f, 1e-5);
}

// planner.c's plan_is_finished: true while no trajectory was ever started (its pointer is
// NULL after plan_init), which the real supervisor.info shows as bit 9 from boot; a
// compressed trajectory alone does not set that pointer.
TEST(PlannerStates, WithoutAnyTrajectoryThePlanIsFinished) {
  Planner p;
  p.init();
  EXPECT_TRUE(p.is_finished(0.0f));
  EXPECT_TRUE(p.is_finished(100.0f));
  ASSERT_EQ(p.takeoff({0, 0, 0}, 0, 1.0f, 0, 2.0f, 10.0f), 0);
  EXPECT_FALSE(p.is_finished(10.5f));
  EXPECT_TRUE(p.is_finished(12.0f));
  p.init();
  EXPECT_TRUE(p.is_finished(10.5f));
}

TEST(PlannerStates, TakeoffOnlyFromIdleLandNotTwice) {
  Planner p;
  p.init();
  EXPECT_TRUE(p.is_stopped());
  EXPECT_EQ(p.takeoff({0, 0, 0}, 0, 1.0f, 0, 2.0f, 10.0f), 0);
  EXPECT_EQ(p.state(), TrajectoryState::Flying);
  EXPECT_EQ(p.takeoff({0, 0, 0}, 0, 1.0f, 0, 2.0f, 10.0f), 1);
  // Rest at the start, at the goal at the end, holds after the end.
  TrajEval s = p.current_goal(10.0f);
  EXPECT_NEAR(s.pos.z, 0.0f, 1e-6);
  TrajEval mid = p.current_goal(11.0f);
  EXPECT_NEAR(mid.pos.z, 0.5f, 1e-5);  // symmetric rest-to-rest profile
  TrajEval e = p.current_goal(12.5f);
  EXPECT_NEAR(e.pos.z, 1.0f, 1e-5);
  EXPECT_NEAR(e.vel.z, 0.0f, 1e-6);
  EXPECT_FALSE(p.is_finished(11.9f));
  EXPECT_TRUE(p.is_finished(12.0f));
  EXPECT_EQ(p.land({0, 0, 1}, 0, 0.0f, 0, 2.0f, 13.0f), 0);
  EXPECT_EQ(p.state(), TrajectoryState::Landing);
  EXPECT_EQ(p.land({0, 0, 1}, 0, 0.0f, 0, 2.0f, 13.0f), 1);
}

TEST(PlannerGoTo, SmoothStartsFromCurrentMotionLinearHasConstantVelocity) {
  Planner p;
  p.init();
  ASSERT_EQ(p.takeoff({0, 0, 0}, 0, 1.0f, 0, 2.0f, 0.0f), 0);
  const TrajEval before = p.current_goal(1.0f);  // mid-takeoff, moving up
  ASSERT_EQ(p.go_to(false, false, {0.5f, 0, 1}, 0, 2.0f, 1.0f), 0);
  const TrajEval start = p.current_goal(1.0f);
  expect_vec(start.pos, before.pos, 1e-5f, "pos");
  expect_vec(start.vel, before.vel, 1e-5f, "vel");
  const TrajEval end = p.current_goal(3.0f);
  expect_vec(end.pos, {0.5f, 0, 1}, 1e-4f, "goal");

  ASSERT_EQ(p.go_to(true, true, {1.0f, 0, 0}, 0, 2.0f, 5.0f), 0);  // relative, linear
  const TrajEval l0 = p.current_goal(5.0f), l1 = p.current_goal(6.0f), l2 = p.current_goal(7.0f);
  EXPECT_NEAR(l0.vel.x, 0.5f, 1e-4);
  EXPECT_NEAR(l1.vel.x, 0.5f, 1e-4);
  EXPECT_NEAR(l2.pos.x, 1.5f, 1e-4);
}

TEST(PlannerGoTo, YawTakesTheShortestWay) {
  Planner p;
  p.init();
  ASSERT_EQ(p.takeoff({0, 0, 0}, 3.0f, 1.0f, 3.0f, 1.0f, 0.0f), 0);
  ASSERT_EQ(p.go_to(false, false, {0, 0, 1}, -3.0f, 1.0f, 2.0f), 0);
  // From 3 rad to -3 rad is +0.283 rad the short way, not -6 rad.
  EXPECT_NEAR(p.current_goal(3.0f).yaw, 3.0f + (2 * 3.14159265f - 6.0f), 1e-4);
}

TEST(PlannerInput, RejectsBadDurationsAndNaN) {
  Planner p;
  p.init();
  EXPECT_EQ(p.takeoff({}, 0, 1.0f, 0, 0.0f, 0), 1);
  EXPECT_EQ(p.takeoff({}, 0, 1.0f, 0, -1.0f, 0), 1);
  EXPECT_EQ(p.takeoff({}, 0, std::nanf(""), 0, 1.0f, 0), 1);
  EXPECT_TRUE(p.is_stopped());
}

TEST(Flatness, HoverHasNoRatesAndYawRatePassesThrough) {
  const Vec3 w = flatness_omega({}, {}, 0.3f, 0.7f);
  EXPECT_NEAR(w.x, 0, 1e-6);
  EXPECT_NEAR(w.y, 0, 1e-6);
  EXPECT_NEAR(w.z, 0.7f, 1e-6);
  // Jerk forward at yaw 0 tips the thrust forward: positive pitch rate (about +y).
  const Vec3 j = flatness_omega({}, {1, 0, 0}, 0, 0);
  EXPECT_GT(j.y, 0);
  EXPECT_NEAR(j.x, 0, 1e-6);
}

}  // namespace
}  // namespace crazysim::fw
