#include "runtime/monitor/predicate_plan.h"

#include <gtest/gtest.h>

namespace crazysim::rt {
namespace {

dsl::PredicatePtr leaf(dsl::SignalKind k, dsl::DroneSet drones) {
  auto p = std::make_shared<dsl::Predicate>();
  p->kind = dsl::signal_is_bool(k) ? dsl::Predicate::Kind::Bool : dsl::Predicate::Kind::Compare;
  p->signal.kind = k;
  p->signal.drones = std::move(drones);
  p->unit = "m";
  return p;
}

dsl::PredicatePtr node(dsl::Predicate::Kind k, std::vector<dsl::PredicatePtr> children) {
  auto p = std::make_shared<dsl::Predicate>();
  p->kind = k;
  p->children = std::move(children);
  return p;
}

// `not crashed(cf)`: one drone variable, kept per drone up to the root.
TEST(PredicatePlan, OneFleetStaysPerDroneToTheRoot) {
  auto p = node(dsl::Predicate::Kind::Not, {leaf(dsl::SignalKind::Crashed, {0, 1, 2})});
  PredicatePlan plan(*p);
  EXPECT_EQ(plan.problem(), "");
  ASSERT_EQ(plan.variables().size(), 1u);
  EXPECT_EQ(plan.nodes()[0].out_domain, 0);
  EXPECT_EQ(plan.nodes()[1].polarity, -1);
  EXPECT_FALSE(plan.nodes()[1].reduce);
}

// A single drone is one value; the same set twice is the same variable.
TEST(PredicatePlan, SameSetIsOneVariableAndSingleDronesNone) {
  auto p = node(dsl::Predicate::Kind::Or,
                {leaf(dsl::SignalKind::Altitude, {0, 1}),
                 node(dsl::Predicate::Kind::And, {leaf(dsl::SignalKind::Landed, {0, 1}),
                                                  leaf(dsl::SignalKind::Flying, {2})})});
  PredicatePlan plan(*p);
  EXPECT_EQ(plan.problem(), "");
  EXPECT_EQ(plan.variables().size(), 1u);
  EXPECT_EQ(plan.variables()[0].mentions, 2);
  EXPECT_EQ(plan.variables()[0].lca, 0);
}

// Two fleets that meet once are each reduced at their side; the separation's pairs at
// its leaf (the closest pair, never listed).
TEST(PredicatePlan, FleetsThatMeetAreReducedAtTheirSide) {
  auto p = node(dsl::Predicate::Kind::And, {leaf(dsl::SignalKind::Altitude, {0, 1}),
                                            leaf(dsl::SignalKind::Separation, {0, 1, 2})});
  PredicatePlan plan(*p);
  EXPECT_EQ(plan.problem(), "");
  EXPECT_EQ(plan.nodes()[0].out_domain, 0);  // the altitude's drones, per drone
  EXPECT_TRUE(plan.nodes()[2].reduce);
  EXPECT_TRUE(plan.variables()[1].pairs.empty());
  EXPECT_EQ(plan.unit(), "m");
}

TEST(PredicatePlan, UnitIsEmptyWhenLeavesDiffer) {
  auto p = node(dsl::Predicate::Kind::And,
                {leaf(dsl::SignalKind::Altitude, {0}), leaf(dsl::SignalKind::Landed, {0})});
  EXPECT_EQ(PredicatePlan(*p).unit(), "");
  auto q = leaf(dsl::SignalKind::Inside, {0});
  EXPECT_EQ(PredicatePlan(*q).unit(), "m");
}

}  // namespace
}  // namespace crazysim::rt
