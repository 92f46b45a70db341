#include "firmware/crtp/setpoint_decoders.h"

#include <gtest/gtest.h>

#include "firmware/quatcompress.h"
#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::Pack;

setpoint_t decode(const Pack& p) {
  setpoint_t sp;
  EXPECT_TRUE(decode_generic_setpoint(p.to(CrtpPort::GenericSetpoint, 0), &sp));
  return sp;
}

TEST(GenericSetpoint, VelocityWorldLegacyNegatesYawRate) {
  setpoint_t sp = decode(Pack().u8(1).f(0.1f).f(0.2f).f(0.3f).f(10.0f));
  EXPECT_EQ(sp.mode.x, modeVelocity);
  EXPECT_EQ(sp.mode.z, modeVelocity);
  EXPECT_FLOAT_EQ(sp.velocity.y, 0.2f);
  EXPECT_EQ(sp.mode.yaw, modeVelocity);
  EXPECT_FLOAT_EQ(sp.attitudeRate.yaw, -10.0f);
  EXPECT_FALSE(sp.velocity_body);
  sp = decode(Pack().u8(8).f(0.1f).f(0.2f).f(0.3f).f(10.0f));
  EXPECT_FLOAT_EQ(sp.attitudeRate.yaw, 10.0f);
}

TEST(GenericSetpoint, ZDistanceHoverAltHoldPosition) {
  setpoint_t sp = decode(Pack().u8(2).f(5.0f).f(-3.0f).f(20.0f).f(0.7f));
  EXPECT_EQ(sp.mode.roll, modeAbs);
  EXPECT_FLOAT_EQ(sp.attitude.roll, 5.0f);
  EXPECT_FLOAT_EQ(sp.attitude.pitch, -3.0f);
  EXPECT_EQ(sp.mode.z, modeAbs);
  EXPECT_FLOAT_EQ(sp.position.z, 0.7f);
  EXPECT_FLOAT_EQ(sp.attitudeRate.yaw, -20.0f);
  sp = decode(Pack().u8(9).f(5.0f).f(-3.0f).f(20.0f).f(0.7f));
  EXPECT_FLOAT_EQ(sp.attitudeRate.yaw, 20.0f);

  sp = decode(Pack().u8(5).f(0.5f).f(-0.25f).f(30.0f).f(0.4f));
  EXPECT_TRUE(sp.velocity_body);
  EXPECT_EQ(sp.mode.x, modeVelocity);
  EXPECT_EQ(sp.mode.z, modeAbs);
  EXPECT_FLOAT_EQ(sp.velocity.y, -0.25f);
  EXPECT_FLOAT_EQ(sp.attitudeRate.yaw, -30.0f);
  sp = decode(Pack().u8(10).f(0.5f).f(-0.25f).f(30.0f).f(0.4f));
  EXPECT_FLOAT_EQ(sp.attitudeRate.yaw, 30.0f);

  sp = decode(Pack().u8(4).f(1).f(2).f(3).f(0.2f));
  EXPECT_EQ(sp.mode.z, modeVelocity);
  EXPECT_FLOAT_EQ(sp.velocity.z, 0.2f);

  sp = decode(Pack().u8(7).f(1).f(-2).f(0.5f).f(90.0f));
  EXPECT_EQ(sp.mode.x, modeAbs);
  EXPECT_EQ(sp.mode.yaw, modeAbs);
  EXPECT_FLOAT_EQ(sp.position.y, -2.0f);
  EXPECT_FLOAT_EQ(sp.attitude.yaw, 90.0f);
}

TEST(GenericSetpoint, FullStateInMillimetresAndStop) {
  const float q[4] = {0, 0, 0, 1};
  Pack p;
  p.u8(6).i16(1000).i16(-500).i16(250).i16(100).i16(0).i16(-100).i16(0).i16(0).i16(9810);
  p.u32(quat_compress(q)).i16(1000).i16(0).i16(-1000);
  EXPECT_EQ(p.b.size(), 29u);
  setpoint_t sp = decode(p);
  EXPECT_FLOAT_EQ(sp.position.x, 1.0f);
  EXPECT_FLOAT_EQ(sp.position.y, -0.5f);
  EXPECT_FLOAT_EQ(sp.velocity.z, -0.1f);
  EXPECT_FLOAT_EQ(sp.acceleration.z, 9.81f);
  EXPECT_EQ(sp.mode.quat, modeAbs);
  EXPECT_NEAR(sp.attitudeQuaternion.w, 1.0f, 1e-6);
  EXPECT_NEAR(sp.attitudeRate.roll, 57.29578f, 1e-3);
  EXPECT_NEAR(sp.attitudeRate.yaw, -57.29578f, 1e-3);
  sp = decode(Pack().u8(0));
  EXPECT_EQ(sp.mode.z, modeDisable);
  EXPECT_EQ(sp.thrust, 0);
}

TEST(GenericSetpoint, ManualAndBadLengths) {
  setpoint_t sp = decode(Pack().u8(11).f(10).f(-5).f(45).u16(30000).u8(1));
  EXPECT_EQ(sp.mode.roll, modeVelocity);
  EXPECT_FLOAT_EQ(sp.attitudeRate.roll, 10.0f);
  EXPECT_EQ(sp.thrust, 30000);
  setpoint_t bad;
  EXPECT_FALSE(decode_generic_setpoint(Pack().u8(1).f(1).to(CrtpPort::GenericSetpoint, 0), &bad));
  EXPECT_FALSE(decode_generic_setpoint(Pack().u8(42).to(CrtpPort::GenericSetpoint, 0), &bad));
  EXPECT_FALSE(decode_generic_setpoint(
      Pack().u8(7).f(NAN).f(0).f(0).f(0).to(CrtpPort::GenericSetpoint, 0), &bad));
}

TEST(Rpyt, ThrustLockedUntilZeroThenCapped) {
  RpytDecoder d;
  setpoint_t sp;
  ASSERT_TRUE(d.decode(Pack().f(1).f(2).f(30).u16(40000).to(CrtpPort::Setpoint, 0), &sp));
  EXPECT_EQ(sp.thrust, 0);  // locked
  ASSERT_TRUE(d.decode(Pack().f(0).f(0).f(0).u16(0).to(CrtpPort::Setpoint, 0), &sp));
  ASSERT_TRUE(d.decode(Pack().f(1).f(2).f(30).u16(40000).to(CrtpPort::Setpoint, 0), &sp));
  EXPECT_EQ(sp.thrust, 40000);
  EXPECT_FLOAT_EQ(sp.attitude.roll, 1.0f);
  EXPECT_FLOAT_EQ(sp.attitude.pitch, 2.0f);
  EXPECT_FLOAT_EQ(sp.attitudeRate.yaw, -30.0f);
  EXPECT_EQ(sp.mode.z, modeDisable);
  ASSERT_TRUE(d.decode(Pack().f(0).f(0).f(0).u16(65000).to(CrtpPort::Setpoint, 0), &sp));
  EXPECT_EQ(sp.thrust, 60000);
  ASSERT_TRUE(d.decode(Pack().f(0).f(0).f(0).u16(999).to(CrtpPort::Setpoint, 0), &sp));
  EXPECT_EQ(sp.thrust, 0);
  EXPECT_FALSE(d.decode(Pack().f(0).to(CrtpPort::Setpoint, 0), &sp));
}

TEST(SetpointPriority, CrtpSetpointDisablesHighLevelNotifyStopHandsBack) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  for (int i = 0; i < 200; ++i) cf.tick(in);
  Stack& s = cf.stack();
  EXPECT_EQ(s.commander.active_priority(), kCommanderPriorityHighLevel);
  cf.receive(Pack().u8(7).f(0).f(0).f(0.5f).f(0).to(CrtpPort::GenericSetpoint, 0));
  EXPECT_EQ(s.commander.active_priority(), kCommanderPriorityCrtp);
  EXPECT_TRUE(s.hlc.planner.is_disabled());
  for (int i = 0; i < 20; ++i) cf.tick(in);
  EXPECT_EQ(s.setpoint.mode.z, modeAbs);  // the HLC's null setpoints are refused now
  cf.receive(Pack().u8(0).u32(100).to(CrtpPort::GenericSetpoint, 1));
  EXPECT_EQ(s.commander.active_priority(), kCommanderPriorityHighLevel);
  EXPECT_TRUE(s.hlc.planner.is_stopped());
  for (int i = 0; i < 20; ++i) cf.tick(in);
  EXPECT_EQ(s.setpoint.mode.z, modeDisable);  // idle null setpoint again: motors off
}

}  // namespace
}  // namespace crazysim::fw
