#include "runtime/world/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/world/airframe.h"

namespace crazysim::rt {
namespace {

constexpr double kG = 9.81;

// PWM that makes one motor of a cf21 push `thrust_N` at battery voltage `vbat`,
// by inverting the thrust(V) cubic (bisection; the cubic rises over 0.5..4.2 V).
std::uint16_t pwm_for_thrust(const Airframe& af, double thrust_N, double vbat) {
  double lo = 0.5, hi = vbat;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (af.thrust.thrust_N(mid) < thrust_N ? lo : hi) = mid;
  }
  return static_cast<std::uint16_t>(std::lround(lo / vbat * 65535));
}

void step(World& w, dsl::SimTime& now) {
  w.begin_tick(now);
  for (int p = 0; p < w.partition_count(); ++p) w.step_partition(p);
  w.end_tick();
  now += World::kStep;
}

DroneBodyConfig at_height(double z) {
  DroneBodyConfig c;
  c.position_m = {0, 0, z};
  return c;
}

TEST(World, HoverThrustEqualsWeight) {
  dsl::WorldSpec spec;
  World w(spec, {at_height(1.0)}, 1);
  const Airframe& af = airframe(DroneModel::Cf21);
  // A fixed terminal voltage: the cell's sag is tested on its own.
  w.set_battery_override(0, 3.9);
  const auto pwm = pwm_for_thrust(af, af.mass_kg * kG / 4, 3.9);
  w.set_motor_pwm(0, {pwm, pwm, pwm, pwm});
  dsl::SimTime now = 0;
  for (int i = 0; i < 300; ++i) step(w, now);  // motors settle (12 time constants)
  // Free flight: the accelerometer reads thrust / mass.
  const double sf = w.truth(0).specific_force_body_mps2.z();
  EXPECT_NEAR(sf, kG, 0.01 * kG);
  const double v0 = w.truth(0).velocity_mps.z();
  for (int i = 0; i < 500; ++i) step(w, now);
  const double accel = (w.truth(0).velocity_mps.z() - v0) / 0.5;
  EXPECT_LT(std::abs(accel), 0.01 * kG);
  EXPECT_FALSE(w.truth(0).on_ground);
  EXPECT_FALSE(w.truth(0).crashed);
}

TEST(World, DropFromOneMetreFallsAsGravityPredictsThenRests) {
  dsl::WorldSpec spec;
  World w(spec, {at_height(1.0)}, 1);
  const Airframe& af = airframe(DroneModel::Cf21);
  // Reference: gravity and the body's quadratic drag, integrated with 1 us steps.
  const double drag_per_kg = 0.5 * 1.225 * af.body_drag_z_m2 / af.mass_kg;
  double ref_z = 1.0, ref_v = 0;
  auto advance_reference = [&] {
    for (int k = 0; k < 1000; ++k) {
      ref_v += (-kG + drag_per_kg * ref_v * ref_v) * 1e-6;
      ref_z += ref_v * 1e-6;
    }
  };
  dsl::SimTime now = 0;
  double touchdown_s = -1, ref_touchdown_s = -1;
  for (int i = 0; i < 1500; ++i) {
    step(w, now);
    advance_reference();
    const double t = dsl::time_to_seconds(now);
    const DroneTruth& s = w.truth(0);
    if (touchdown_s < 0 && s.on_ground) touchdown_s = t;
    if (ref_touchdown_s < 0 && ref_z <= af.foot_depth_m) ref_touchdown_s = t;
    if (touchdown_s < 0) {
      // 1 ms semi-implicit Euler: off by g h t / 2 at most (2 mm here).
      EXPECT_NEAR(s.position_m.z(), ref_z, 2.5e-3) << "t = " << t;
      EXPECT_NEAR(s.velocity_mps.z(), ref_v, 0.01) << "t = " << t;
      // Free fall: the accelerometer reads only the drag.
      EXPECT_NEAR(s.specific_force_body_mps2.z(), drag_per_kg * ref_v * ref_v, 0.05) << t;
      // And the fall is close to the vacuum parabola (drag takes under 2 % of it).
      EXPECT_NEAR(s.position_m.z(), 1.0 - 0.5 * kG * t * t, 0.02) << "t = " << t;
    }
  }
  EXPECT_NEAR(touchdown_s, ref_touchdown_s, 0.0015);
  EXPECT_NEAR(touchdown_s, std::sqrt(2 * (1.0 - af.foot_depth_m) / kG), 0.02);
  const DroneTruth& s = w.truth(0);
  EXPECT_TRUE(s.on_ground);
  EXPECT_LT(s.velocity_mps.norm(), 1e-3);
  EXPECT_LT(s.omega_body_rps.norm(), 1e-2);
  EXPECT_NEAR(s.position_m.z(), af.foot_depth_m, 2e-3);
  EXPECT_NEAR(s.specific_force_body_mps2.z(), kG, 0.01 * kG);
  // It came down at 4.4 m/s: a hard impact.
  const auto events = w.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "impact");
  EXPECT_TRUE(s.crashed);
}

TEST(World, RestsOnTheFloorWithoutDrift) {
  dsl::WorldSpec spec;
  World w(spec, {at_height(0.0)}, 1);
  dsl::SimTime now = 0;
  const Eigen::Vector3d p0 = w.truth(0).position_m;
  for (int i = 0; i < 2000; ++i) step(w, now);
  const DroneTruth& s = w.truth(0);
  EXPECT_TRUE(s.on_ground);
  EXPECT_LT((s.position_m - p0).norm(), 1e-5);
  EXPECT_NEAR(s.specific_force_body_mps2.z(), kG, 1e-3);
  EXPECT_TRUE(w.take_events().empty());
}

TEST(World, GentleLandingIsNoCrash) {
  dsl::WorldSpec spec;
  World w(spec, {at_height(0.1)}, 1);  // falls 8.5 cm: 1.3 m/s
  dsl::SimTime now = 0;
  for (int i = 0; i < 1000; ++i) step(w, now);
  EXPECT_TRUE(w.truth(0).on_ground);
  EXPECT_FALSE(w.truth(0).crashed);
  EXPECT_LT(w.truth(0).velocity_mps.norm(), 1e-3);
  EXPECT_TRUE(w.take_events().empty());
}

TEST(World, DifferentialThrustTurnsTheRightWay) {
  dsl::WorldSpec spec;
  spec.ground = false;
  const Airframe& af = airframe(DroneModel::Cf21);
  const auto hi = pwm_for_thrust(af, 0.08, 4.2), lo = pwm_for_thrust(af, 0.06, 4.2);
  // Right side (M1, M2) stronger: rolls left side down, negative roll rate.
  // Front (M1, M4) stronger: pitches nose up, negative pitch rate about y.
  // CCW rotors (M1, M3) stronger: their reaction turns the body clockwise.
  struct Case {
    std::array<std::uint16_t, 4> pwm;
    int axis;
  } cases[] = {{{hi, hi, lo, lo}, 0}, {{hi, lo, lo, hi}, 1}, {{hi, lo, hi, lo}, 2}};
  for (const Case& c : cases) {
    DroneBodyConfig body = at_height(1.0);
    body.yaw_rad = 1.0;  // body and world axes differ
    World w(spec, {body}, 1);
    const Eigen::Quaterniond q0 = w.truth(0).attitude;
    w.set_motor_pwm(0, c.pwm);
    dsl::SimTime now = 0;
    for (int i = 0; i < 50; ++i) step(w, now);
    const Eigen::Vector3d omega = w.truth(0).omega_body_rps;
    EXPECT_LT(omega[c.axis], -0.1) << "axis " << c.axis;
    // The attitude turned about that body axis.
    const Eigen::AngleAxisd turn(q0.conjugate() * w.truth(0).attitude);
    EXPECT_GT(turn.angle(), 0.005);
    EXPECT_LT(turn.axis()[c.axis], -0.99) << "axis " << c.axis;
    for (int a = 0; a < 3; ++a)
      if (a != c.axis) {
        EXPECT_LT(std::abs(omega[a]), 0.1 * std::abs(omega[c.axis]));
      }
  }
}

TEST(World, PartitionsFollowTheFleetSize) {
  dsl::WorldSpec spec;
  std::vector<DroneBodyConfig> fleet(130);
  for (int i = 0; i < 130; ++i) fleet[i].position_m = {0.3 * i, 0, 0};
  World w(spec, fleet, 1);
  ASSERT_EQ(w.partition_count(), 3);
  int next = 0;
  for (int p = 0; p < 3; ++p) {
    const auto [b, e] = w.partition_range(p);
    EXPECT_EQ(b, next);
    EXPECT_LE(e - b, 64);
    next = e;
  }
  EXPECT_EQ(next, 130);
  World small(spec, {at_height(0)}, 1);
  EXPECT_EQ(small.partition_count(), 1);
}

TEST(World, BodyConfigAppliesPresetAndMassOverride) {
  dsl::DroneSpec d;
  d.model = dsl::DroneModel::Cf21Upgrade;
  EXPECT_DOUBLE_EQ(body_config(d).mass_kg, 0.0325);
  d.mass_kg = 0.034;
  EXPECT_DOUBLE_EQ(body_config(d).mass_kg, 0.034);
  d.model = static_cast<dsl::DroneModel>(99);  // a value no table names
  EXPECT_THROW(body_config(d), std::invalid_argument);
}

}  // namespace
}  // namespace crazysim::rt
