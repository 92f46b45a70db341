#include "firmware/battery_compensation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::fw {
namespace {

class Compensation : public ::testing::TestWithParam<Propellers> {};

TEST_P(Compensation, MotorModelThrustEqualsCommandedFraction) {
  const PropTable t = prop_table(GetParam());
  BatteryCompensation bc(t);
  for (float vbat : {4.2f, 3.9f, 3.6f}) {
    for (int pwm : {20000, 38000, 50000}) {
      const std::int32_t out = bc.compensate(pwm, vbat);
      // The runtime's motor: V_motor = pwm/65535 * vbat, thrust by the same cubic.
      const double thrust = motor_thrust_n(t, out / 65535.0 * vbat);
      EXPECT_NEAR(thrust, pwm / 65535.0 * t.thrust_max_n, 2e-5) << vbat << " " << pwm;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllProps, Compensation,
                         ::testing::Values(Propellers::Cf21Plus, Propellers::Legacy,
                                           Propellers::ThrustUpgrade));

TEST(CompensationLimits, BelowMinThrustAndDeadBattery) {
  BatteryCompensation bc(prop_table(Propellers::Cf21Plus));
  EXPECT_EQ(bc.compensate(1000, 4.2f), 0);  // 1000/65535*0.12 N < 0.012818 N
  EXPECT_EQ(bc.compensate(40000, 1.9f), 0);
  EXPECT_GT(bc.compensate(40000, 3.7f), bc.compensate(40000, 4.2f));  // lower battery, more duty
}

// Within an ulp of libm's cbrtf, and the correctly rounded root (of the double cbrt) nearly
// always: libm's float cube root itself is not always correctly rounded.
TEST(CubeRoot, WithinAnUlpOfLibm) {
  int exact = 0, n = 0;
  for (float x = -50.0f; x < 50.0f; x += 0.0137f) {
    for (float scale : {1e-6f, 1e-3f, 1.0f, 1e3f}) {
      const float v = x * scale;
      const float ref = std::cbrt(v);
      const float got = cube_root(v);
      EXPECT_LE(std::fabs(got - ref), std::fabs(std::nextafter(ref, 2 * ref + 1) - ref)) << v;
      exact += got == static_cast<float>(std::cbrt(static_cast<double>(v)));
      ++n;
    }
  }
  EXPECT_GE(exact, n - n / 1000);
  EXPECT_EQ(cube_root(0.0f), 0.0f);
  EXPECT_EQ(cube_root(-27.0f), -3.0f);
  EXPECT_TRUE(std::isnan(cube_root(NAN)));
  EXPECT_EQ(cube_root(INFINITY), INFINITY);
}

TEST(PropTables, SpecValues) {
  const PropTable t = prop_table(Propellers::Cf21Plus);
  // platform_defaults_cf2.h's float literals (the vendored release is compared in
  // tests/firmware/differential/battery_compensation_test.cpp).
  EXPECT_EQ(static_cast<float>(t.c0), -0.02476537915958403f);
  EXPECT_EQ(static_cast<float>(t.c3), 0.006776789303971145f);
  EXPECT_EQ(static_cast<float>(t.thrust_min_n), 0.012817578393224994f);
  EXPECT_DOUBLE_EQ(t.thrust_max_n, 0.12);
  EXPECT_DOUBLE_EQ(prop_table(Propellers::ThrustUpgrade).thrust_max_n, 0.18);
  EXPECT_EQ(static_cast<float>(prop_table(Propellers::ThrustUpgrade).thrust_min_n),
            0.01922636758983749f);
  EXPECT_EQ(static_cast<float>(prop_table(Propellers::Legacy).thrust2torque_m),
            0.007350862856566459f);
}

}  // namespace
}  // namespace crazysim::fw
