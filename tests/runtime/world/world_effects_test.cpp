// Cross-drone and environment effects of the world: downwash, collisions, obstacles,
// wind, faults, numerical trouble. Physics only (motor PWM set by hand).
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/world/airframe.h"
#include "runtime/world/contact.h"
#include "runtime/world/world.h"

namespace crazysim::rt {
namespace {

constexpr double kG = 9.81;
constexpr double kVbat = 3.9;

std::uint16_t hover_pwm(double vbat = kVbat) {
  const Airframe& af = airframe(DroneModel::Cf21);
  double lo = 0.5, hi = vbat;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (af.thrust.thrust_N(mid) < af.mass_kg * kG / 4 ? lo : hi) = mid;
  }
  return static_cast<std::uint16_t>(std::lround(lo / vbat * 65535));
}

DroneBodyConfig at(double x, double y, double z) {
  DroneBodyConfig c;
  c.position_m = {x, y, z};
  return c;
}

struct Sim {
  World w;
  dsl::SimTime now = 0;
  std::vector<PhysicsEvent> events;
  Sim(const dsl::WorldSpec& spec, const std::vector<DroneBodyConfig>& d, std::uint64_t seed = 1)
      : w(spec, d, seed) {
    for (int i = 0; i < w.drone_count(); ++i) w.set_battery_override(i, kVbat);
  }
  void hover(int i) {
    const auto p = hover_pwm();
    w.set_motor_pwm(i, {p, p, p, p});
  }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds * 1000));
    for (int k = 0; k < n; ++k) {
      w.begin_tick(now);
      for (int p = 0; p < w.partition_count(); ++p) w.step_partition(p);
      w.end_tick();
      now += World::kStep;
      for (auto& e : w.take_events()) events.push_back(e);
    }
  }
};

TEST(WorldEffects, ADroneUnderAnotherSinks) {
  dsl::WorldSpec spec;
  Sim alone(spec, {at(0, 0, 1.0)});
  Sim pair(spec, {at(0, 0, 1.0), at(0, 0, 1.3)});
  alone.hover(0);
  pair.hover(0);
  pair.hover(1);
  alone.run(0.6);
  pair.run(0.6);
  const double sink_alone = 1.0 - alone.w.truth(0).position_m.z();
  const double sink_below = 1.0 - pair.w.truth(0).position_m.z();
  EXPECT_GT(sink_below - sink_alone, 0.1);  // measurably, tens of centimetres
  // The one above is not pushed by the one below.
  EXPECT_NEAR(pair.w.truth(1).position_m.z(), alone.w.truth(0).position_m.z() + 0.3, 0.01);
  // Sideways, out of the wake, nothing.
  Sim side(spec, {at(0, 0, 1.0), at(0.6, 0, 1.3)});
  side.hover(0);
  side.hover(1);
  side.run(0.6);
  EXPECT_NEAR(side.w.truth(0).position_m.z(), alone.w.truth(0).position_m.z(), 1e-3);
}

// Where the contact model (runtime/world/contact.h) says a body is.
BodyMotion motion(const DroneTruth& t) {
  BodyMotion m;
  m.position_m = t.position_m;
  m.rotation = t.attitude.toRotationMatrix();
  m.velocity_mps = t.velocity_mps;
  return m;
}

bool drones_touch(const DroneTruth& a, const DroneTruth& b) {
  ContactLoads c;
  const Airframe& af = airframe(DroneModel::Cf21);
  add_drone_contact(af, motion(a), af, motion(b), ContactParams{}, c);
  return c.touching;
}

TEST(WorldEffects, FallingOntoAnotherDroneIsACollisionAtTheRightTime) {
  dsl::WorldSpec spec;
  Sim s(spec, {at(0, 0, 0.5), at(0.02, 0, 1.0)});
  s.hover(0);  // drone 1 falls onto it with its motors off
  // Contact when the rotor discs touch: the vertical gap closes to two rotor radii.
  double t_contact = -1;
  for (int i = 0; i < 500; ++i) {
    s.run(0.001);
    if (t_contact < 0 && drones_touch(s.w.truth(0), s.w.truth(1)))
      t_contact = dsl::time_to_seconds(s.now);
  }
  // About when free fall says (the lower one sags a little while its motors spin up).
  EXPECT_NEAR(t_contact, std::sqrt(2 * (0.5 - 2 * 0.0235) / kG), 0.02);
  ASSERT_EQ(s.events.size(), 2u);
  for (const auto& e : s.events) {
    EXPECT_EQ(e.kind, "collision");
    EXPECT_DOUBLE_EQ(dsl::time_to_seconds(e.time), t_contact);
  }
  EXPECT_EQ(s.events[0].drone, 0);
  EXPECT_EQ(s.events[0].other, 1);
  EXPECT_EQ(s.events[1].drone, 1);
  EXPECT_TRUE(s.w.truth(0).crashed);
  EXPECT_TRUE(s.w.truth(1).crashed);
  // The crashed drone's motors stop.
  s.run(0.2);
  for (double t : s.w.truth(0).motor_thrust_N) EXPECT_LT(t, 0.01);
}

TEST(WorldEffects, CollisionAcrossPartitionsIsReportedForBoth) {
  dsl::WorldSpec spec;
  std::vector<DroneBodyConfig> fleet;
  for (int i = 0; i < 8; ++i) fleet.push_back(at(2.0 * i, 5, 0));
  fleet[3] = at(0, 0, 0.5);
  fleet[4] = at(0.02, 0, 1.0);  // falls onto drone 3, in the other partition
  Sim s(spec, fleet);
  ASSERT_EQ(s.w.partition_count(), 2);
  ASSERT_EQ(s.w.partition_range(1).first, 4);
  s.hover(3);
  s.run(0.5);
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].drone, 3);
  EXPECT_EQ(s.events[0].other, 4);
  EXPECT_EQ(s.events[1].drone, 4);
  EXPECT_EQ(s.events[1].other, 3);
  EXPECT_EQ(s.events[0].time, s.events[1].time);
}

TEST(WorldEffects, ClippingAnObstacleCrashesLandingOnItsTopDoesNot) {
  dsl::WorldSpec spec;
  // The box's edge under drone 0's front rotors (they reach x = 0.056 m), not its feet.
  spec.obstacles.push_back(dsl::Obstacle::of(dsl::Box{{0.05, -1, 0}, {1, 1, 0.5}}));
  Sim s(spec, {at(0, 0, 1.0), at(0.5, 0, 0.55)});
  s.run(1.0);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].kind, "obstacle");
  EXPECT_EQ(s.events[0].drone, 0);
  // A rotor disc (centre 3.25 cm ahead, 1.2 cm up, radius 2.35 cm) meets the edge when the
  // centre of mass is 0.5 + sqrt(0.0235^2 - 0.0175^2) - 0.012 = 0.5037 m up.
  const double z_hit = 0.5 + std::sqrt(0.0235 * 0.0235 - 0.0175 * 0.0175) - 0.012;
  EXPECT_NEAR(dsl::time_to_seconds(s.events[0].time), std::sqrt(2 * (1.0 - z_hit) / kG), 0.005);
  EXPECT_TRUE(s.w.truth(0).crashed);
  // Drone 1 dropped 3.5 cm onto the box top and rests there.
  const DroneTruth& top = s.w.truth(1);
  EXPECT_FALSE(top.crashed);
  EXPECT_TRUE(top.on_ground);
  EXPECT_NEAR(top.position_m.z(), 0.5 + airframe(DroneModel::Cf21).foot_depth_m, 1e-3);
  EXPECT_LT(top.velocity_mps.norm(), 1e-3);
}

// The wind carries a hovering drone into the room's wall, or into a post: a prop strike, as
// against a box, named by what it hit; the wall holds the drone inside the room.
TEST(WorldEffects, TheRoomsWallsAndACylinderStrikeAsABoxDoes) {
  for (int post = 0; post < 2; ++post) {
    dsl::WorldSpec spec;
    spec.wind_mps = {2, 0, 0};
    if (post)
      spec.obstacles.push_back(dsl::Obstacle::of(dsl::Cylinder{{0.4, 0, 0}, 0.1, 2}));
    else
      spec.room = dsl::Box{{-1, -1, 0}, {0.5, 1, 3}};
    Sim s(spec, {at(0, 0, 1)});
    s.hover(0);
    double max_x = 0;
    for (int k = 0; k < 1500; ++k) {
      s.run(0.001);
      max_x = std::max(max_x, s.w.truth(0).position_m.x());
    }
    ASSERT_FALSE(s.events.empty()) << post;
    EXPECT_EQ(s.events[0].kind, "obstacle");
    EXPECT_EQ(s.events[0].detail.find(post ? "hit obstacle 1 " : "hit the room's wall "), 0u)
        << s.events[0].detail;
    EXPECT_TRUE(s.w.truth(0).crashed);
    // The rotors (reaching 5.6 cm ahead) stop it short of the surface.
    EXPECT_LT(max_x, (post ? 0.3 : 0.5) - 0.04) << post;
  }
}

TEST(WorldEffects, WindCarriesAHoveringDroneAndGustsFollowTheSeed) {
  dsl::WorldSpec spec;
  spec.wind_mps = {2, 0, 0};
  Sim s(spec, {at(0, 0, 1)});
  s.hover(0);
  s.run(1.0);
  EXPECT_GT(s.w.truth(0).velocity_mps.x(), 0.3);
  EXPECT_NEAR(s.w.truth(0).velocity_mps.y(), 0, 1e-9);

  spec.wind_mps = {};
  spec.gust_mps = 1.0;
  auto trace = [&](std::uint64_t seed) {
    Sim g(spec, {at(0, 0, 1)}, seed);
    g.hover(0);
    std::vector<double> xs;
    for (int i = 0; i < 10; ++i) {
      g.run(0.1);
      xs.push_back(g.w.truth(0).position_m.x());
      EXPECT_LT(g.w.wind_mps().norm(), 6.0);
    }
    return xs;
  };
  EXPECT_EQ(trace(5), trace(5));
  EXPECT_NE(trace(5), trace(6));
}

TEST(WorldEffects, AFailedMotorAndAKilledDrone) {
  dsl::WorldSpec spec;
  Sim s(spec, {at(0, 0, 1), at(1, 0, 1)});
  s.hover(0);
  s.hover(1);
  s.w.set_motor_share(0, 0, 0.0);  // M1 (front right) gone: rolls right and pitches down
  s.w.kill(1, 0);
  s.run(0.1);
  EXPECT_GT(s.w.truth(0).omega_body_rps.x(), 0.5);
  EXPECT_GT(s.w.truth(0).omega_body_rps.y(), 0.5);
  EXPECT_TRUE(s.w.truth(1).crashed);
  EXPECT_LT(s.w.truth(1).velocity_mps.z(), -0.5);  // falls
}

TEST(WorldEffects, NumericalTroubleEndsTheFlightAsAnEvent) {
  dsl::WorldSpec spec;
  DroneBodyConfig tiny = at(0, 0, 1);
  tiny.inertia_kgm2 = {1e-14, 1e-14, 1e-14};
  Sim s(spec, {tiny, at(1, 0, 1)});
  const auto p = hover_pwm();
  s.w.set_motor_pwm(0, {p, 0, 0, 0});
  s.hover(1);
  s.run(0.2);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].kind, "numerical");
  EXPECT_EQ(s.events[0].drone, 0);
  const DroneTruth& t = s.w.truth(0);
  EXPECT_TRUE(t.crashed);
  EXPECT_TRUE(t.position_m.allFinite());
  EXPECT_TRUE(t.attitude.coeffs().allFinite());
  EXPECT_FALSE(s.w.truth(1).crashed);  // the other drone flies on
}

TEST(WorldEffects, BatterySagsUnderLoadAndFeedsTheMotors) {
  dsl::WorldSpec spec;
  World w(spec, {at(0, 0, 1)}, 1);
  const auto p = hover_pwm(4.0);
  w.set_motor_pwm(0, {p, p, p, p});
  dsl::SimTime now = 0;
  for (int i = 0; i < 500; ++i) {
    w.begin_tick(now);
    w.step_partition(0);
    w.end_tick();
    now += World::kStep;
  }
  const DroneTruth& t = w.truth(0);
  EXPECT_GT(t.battery_current_a, 1.0);
  EXPECT_LT(t.battery_v, 4.0);
  EXPECT_GT(t.battery_v, 3.6);
  EXPECT_LT(t.battery_charge, 1.0);
}

TEST(WorldEffects, GroundEffectLiftsAHoverThrustDroneOffTheFloor) {
  dsl::WorldSpec spec;
  Sim s(spec, {at(0, 0, 0)});
  s.hover(0);
  s.run(0.5);
  // Hover thrust in free air is weight; near the floor it is more, so it rises.
  EXPECT_GT(s.w.truth(0).position_m.z(), 0.03);
}

}  // namespace
}  // namespace crazysim::rt
