#include "firmware/power_distribution.h"

#include <gtest/gtest.h>

namespace crazysim::fw {
namespace {

motors_thrust_uncapped_t mix(float thrust, std::int16_t roll, std::int16_t pitch,
                             std::int16_t yaw) {
  PowerDistribution pd(prop_table(Propellers::Cf21Plus));
  control_t c;
  c.thrust = thrust;
  c.roll = roll;
  c.pitch = pitch;
  c.yaw = yaw;
  motors_thrust_uncapped_t out;
  pd.distribute(c, &out);
  return out;
}

TEST(LegacyMix, ThrustOnly) {
  auto m = mix(30000, 0, 0, 0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.list[i], 30000);
}

TEST(LegacyMix, SignsPerMotor) {
  // M1 = T - r + p + y; M2 = T - r - p - y; M3 = T + r - p + y; M4 = T + r + p - y,
  // r = roll/2, p = pitch/2.
  auto roll = mix(30000, 1000, 0, 0);  // roll right: left motors (M3, M4) up
  EXPECT_EQ(roll.list[0], 29500);
  EXPECT_EQ(roll.list[1], 29500);
  EXPECT_EQ(roll.list[2], 30500);
  EXPECT_EQ(roll.list[3], 30500);
  auto pitch = mix(30000, 0, 1000, 0);  // nose up (legacy +): front motors (M1, M4) up
  EXPECT_EQ(pitch.list[0], 30500);
  EXPECT_EQ(pitch.list[1], 29500);
  EXPECT_EQ(pitch.list[2], 29500);
  EXPECT_EQ(pitch.list[3], 30500);
  auto yaw = mix(30000, 0, 0, 1000);  // not halved
  EXPECT_EQ(yaw.list[0], 31000);
  EXPECT_EQ(yaw.list[1], 29000);
  EXPECT_EQ(yaw.list[2], 31000);
  EXPECT_EQ(yaw.list[3], 29000);
}

TEST(ForceTorqueMix, SignsAndClampAtZero) {
  const PropTable t = prop_table(Propellers::Cf21Plus);
  PowerDistribution pd(t);
  control_t c;
  c.controlMode = controlModeForceTorque;
  c.thrustSi = 0.4f;
  c.torqueX = 0.001f;
  motors_thrust_uncapped_t out;
  pd.distribute(c, &out);
  EXPECT_LT(out.list[0], out.list[2]);  // +roll torque: left motors up
  EXPECT_LT(out.list[1], out.list[3]);
  const float arm = 0.7071f * 0.046f;
  const float f1 = 0.1f - 0.001f / (4 * arm);
  EXPECT_NEAR(out.list[0], f1 / 0.12f * 65535.0f, 30);
  c.torqueX = 0;
  c.torqueY = 0.001f;  // nose down: back motors (M2, M3) up
  pd.distribute(c, &out);
  EXPECT_LT(out.list[0], out.list[1]);
  EXPECT_LT(out.list[3], out.list[2]);
  c.torqueY = 0;
  c.torqueZ = 0.001f;  // yaw left: CW motors (M2, M4) up
  pd.distribute(c, &out);
  EXPECT_LT(out.list[0], out.list[1]);
  EXPECT_LT(out.list[2], out.list[3]);
  c.thrustSi = 0;
  c.torqueZ = 0;
  c.torqueX = 0.01f;
  pd.distribute(c, &out);
  EXPECT_EQ(out.list[0], 0);  // negative forces clamp to 0
}

TEST(Cap, SubtractsExcessFromAllAndKeepsIdle) {
  PowerDistribution pd(prop_table(Propellers::Cf21Plus));
  motors_thrust_uncapped_t in;
  in.list[0] = 70000;
  in.list[1] = 60000;
  in.list[2] = 2000;
  in.list[3] = -5000;
  motors_thrust_pwm_t out;
  pd.cap(in, &out);
  EXPECT_EQ(out.list[0], 65535);
  EXPECT_EQ(out.list[1], 60000 - 4465);
  EXPECT_EQ(out.list[2], 0);  // 2000 - 4465 < 0 -> idle 0
  EXPECT_EQ(out.list[3], 0);
  pd.idleThrust = 3000;
  pd.cap(in, &out);
  EXPECT_EQ(out.list[2], 3000);
  EXPECT_EQ(out.list[3], 3000);
}

}  // namespace
}  // namespace crazysim::fw
