// Contact (runtime/world/contact.h): the shapes, equal and opposite loads, the crash rule;
// flown, a head-on swap that ends with both drones on the floor and their frames never
// overlapping by more than 1 cm, and a flight into a box.
#include "runtime/world/contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dsl/frontend.h"
#include "runtime/sim/simulation.h"
#include "runtime/world/world.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

const Airframe& cf21() { return airframe(DroneModel::Cf21); }

BodyMotion at(double x, double y, double z, double vx = 0) {
  BodyMotion m;
  m.position_m = {x, y, z};
  m.velocity_mps = {vx, 0, 0};
  return m;
}

TEST(Contact, ShapesAreAHubAndFourRotorDiscsInThePropellersPlane) {
  const auto s = contact_spheres(cf21());
  EXPECT_FALSE(s[0].rotor);
  for (int m = 1; m < kContactSpheres; ++m) {
    EXPECT_TRUE(s[m].rotor);
    EXPECT_DOUBLE_EQ(s[m].radius_m, cf21().rotor_radius_m);
    EXPECT_NEAR(std::hypot(s[m].center_body_m.x(), s[m].center_body_m.y()), cf21().arm_m, 1e-12);
  }
  EXPECT_NEAR(contact_reach_m(cf21()), std::hypot(cf21().arm_m, cf21().top_height_m) + 0.0235,
              1e-9);
}

TEST(Contact, FarApartNothingTouches) {
  ContactLoads c;
  add_drone_contact(cf21(), at(0, 0, 1), cf21(), at(0.2, 0, 1), ContactParams{}, c);
  EXPECT_FALSE(c.touching);
  EXPECT_EQ(c.force_N.norm(), 0);
}

TEST(Contact, TouchingDronesPushEachOtherEquallyAndOppositely) {
  // Head-on, rotors overlapping by 4 mm, closing at 2 m/s.
  const double d = 2 * 0.046 * std::sqrt(0.5) + 2 * 0.0235 - 0.004;
  const BodyMotion a = at(0, 0.001, 1, 1), b = at(d, 0, 1.002, -1);
  ContactLoads on_a, on_b;
  add_drone_contact(cf21(), a, cf21(), b, ContactParams{}, on_a);
  add_drone_contact(cf21(), b, cf21(), a, ContactParams{}, on_b);
  ASSERT_TRUE(on_a.touching);
  ASSERT_TRUE(on_b.touching);
  EXPECT_LT(on_a.force_N.x(), 0);  // A is pushed back
  EXPECT_NEAR((on_a.force_N + on_b.force_N).norm(), 0, 1e-9);
  // Angular momentum about the world origin is kept too: torques balance with r x F.
  const Eigen::Vector3d l = on_a.torque_Nm + a.position_m.cross(on_a.force_N) + on_b.torque_Nm +
                            b.position_m.cross(on_b.force_N);
  EXPECT_NEAR(l.norm(), 0, 1e-9);
  EXPECT_NEAR(on_a.overlap_m, 0.004, 1e-3);
  EXPECT_NEAR(on_a.closing_mps, 2, 0.01);
  EXPECT_TRUE(on_a.rotor_struck);
}

TEST(Contact, TheCrashRuleIsAStruckSpinningRotorOrAFastBlow) {
  ContactLoads c;
  c.touching = true;
  c.rotor_struck = true;
  c.closing_mps = 0.1;
  EXPECT_TRUE(contact_crashes(c, true));    // prop strike
  EXPECT_FALSE(contact_crashes(c, false));  // a stopped rotor nudged slowly
  c.closing_mps = 1.5;
  EXPECT_TRUE(contact_crashes(c, false));  // too fast, spinning or not
  c.touching = false;
  EXPECT_FALSE(contact_crashes(c, true));
}

TEST(Contact, ABoxPushesOutThroughTheNearestFace) {
  const Shape box = Shape::box({0.05, -0.5, 0}, {0.5, 0.5, 2});
  ContactLoads c;
  add_shape_contact(cf21(), at(0, 0, 1, 0.5), box, ContactParams{}, c);
  ASSERT_TRUE(c.touching);
  EXPECT_LT(c.force_N.x(), 0);
  EXPECT_TRUE(c.rotor_struck);
  EXPECT_NEAR(c.closing_mps, 0.5, 1e-9);
}

// Two drones swap places head-on at 1 m/s each: they touch, push each other back (the
// momentum is exchanged), crash on a prop strike and fall; their frames never overlap by
// more than 1 cm, and both end on the floor.
TEST(ContactFlown, AHeadOnSwapEndsWithBothDronesOnTheFloor) {
  dsl::Scenario s = testing::load(R"(
scenario "head-on"
duration 8 s
positioning perfect
drone a at (0, 0, 0) m
drone b at (2, 0, 0) m
at 0.5 s: all.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: a.go_to(position: (4, 0, 1) m, duration: 4 s)
at 3 s: b.go_to(position: (-2, 0, 1) m, duration: 4 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  // The frames: rotor discs at the arm's end, touching at 2 (arm / sqrt 2 + rotor radius).
  const double frames_m = 2 * (0.046 * std::sqrt(0.5) + 0.0235);
  double closest_m = 1e9, speed_at_contact = 0;
  while (sim.step()) {
    const double d = (sim.world().truth(0).position_m - sim.world().truth(1).position_m).norm();
    if (d < closest_m) closest_m = d;
    if (speed_at_contact == 0 && d < frames_m + 0.01)
      speed_at_contact =
          (sim.world().truth(0).velocity_mps - sim.world().truth(1).velocity_mps).norm();
  }
  EXPECT_GT(speed_at_contact, 1.5);  // about 2 m/s closing
  EXPECT_GT(closest_m, frames_m - 0.01);
  const RunResult r = sim.result();
  int collisions = 0;
  for (const auto& e : r.events)
    if (e.kind == "collision") ++collisions;
  EXPECT_EQ(collisions, 2);  // each drone for itself
  for (int i = 0; i < 2; ++i) {
    const DroneTruth& t = sim.world().truth(i);
    EXPECT_TRUE(t.crashed);
    EXPECT_EQ(t.crash_cause, CrashCause::Collision);
    EXPECT_TRUE(t.on_ground);
    EXPECT_LT(t.position_m.z(), 0.1);
  }
  // They bounced: a is left of b, on its own side of the meeting point.
  EXPECT_LT(sim.world().truth(0).position_m.x(), sim.world().truth(1).position_m.x());
}

TEST(ContactFlown, AFlightIntoABoxStopsAtItsSurface) {
  dsl::Scenario s = testing::load(R"(
scenario "box"
duration 8 s
positioning perfect
world { obstacle box(min: (0.8, -0.5, 0) m, max: (1.2, 0.5, 2) m) }
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: cf1.go_to(position: (2, 0, 1) m, duration: 3 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  double front_m = -1e9;
  while (sim.step()) front_m = std::max(front_m, sim.world().truth(0).position_m.x());
  // The rotor discs reach 5.6 cm ahead of the centre (yaw 0): at most 1 cm into the box,
  // with a few millimetres for the pitch of the blow.
  EXPECT_LT(front_m, 0.8 - 0.056 + 0.015);
  const RunResult r = sim.result();
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.front().kind, "obstacle");
  EXPECT_TRUE(sim.world().truth(0).crashed);
  EXPECT_TRUE(sim.world().truth(0).on_ground);
}

}  // namespace
}  // namespace crazysim::rt
