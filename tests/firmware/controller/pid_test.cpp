#include "firmware/controller/pid.h"

#include <gtest/gtest.h>

#include "firmware/controller/attitude_pid.h"
#include "firmware/controller/controller_pid.h"
#include "firmware/controller/position_pid.h"
#include "firmware/crazyflie.h"

namespace crazysim::fw {
namespace {

TEST(PidCore, ProportionalIntegralDerivativeOnMeasurement) {
  PidObject pid;
  pid_init(pid, 0, 2.0f, 10.0f, 0.5f, 0, 0.01f, 100, 20, false);
  pid_reset(pid, 1.0f);
  pid.desired = 3.0f;
  // Error 2, measurement unchanged since the reset: no D kick from the setpoint jump.
  float out = pid_update(pid, 1.0f, false);
  EXPECT_FLOAT_EQ(pid.outP, 4.0f);
  EXPECT_FLOAT_EQ(pid.outD, 0.0f);
  EXPECT_FLOAT_EQ(pid.integ, 0.02f);
  EXPECT_FLOAT_EQ(out, 4.0f + 10.0f * 0.02f);
  // Measurement rises 0.1 in 10 ms: D = -0.5 * 10.
  pid_update(pid, 1.1f, false);
  EXPECT_NEAR(pid.outD, -0.5f * 10.0f, 1e-4);
}

TEST(PidCore, IntegralClampedBeforeGainAndOutputClampOptional) {
  PidObject pid;
  pid_init(pid, 0, 0.0f, 2.0f, 0, 0, 1.0f, 1, 0, false);
  pid.iLimit = 3.0f;
  pid.desired = 10.0f;
  for (int i = 0; i < 5; ++i) pid_update(pid, 0.0f, false);
  EXPECT_FLOAT_EQ(pid.integ, 3.0f);
  EXPECT_FLOAT_EQ(pid.outI, 6.0f);
  pid.outputLimit = 1.5f;
  EXPECT_FLOAT_EQ(pid_update(pid, 0.0f, false), 1.5f);
  pid.outputLimit = 0;  // 0 = no clamp
  EXPECT_FLOAT_EQ(pid_update(pid, 0.0f, false), 6.0f);
}

TEST(PidCore, YawErrorWrapped) {
  PidObject pid;
  pid_init(pid, 0, 1.0f, 0, 0, 0, 0.002f, 500, 0, false);
  pid_reset(pid, 170.0f);
  pid.desired = -170.0f;
  EXPECT_FLOAT_EQ(pid_update(pid, 170.0f, true), 20.0f);  // not -340
}

TEST(PidDefaults, GainsAndLimitsOfTheRealFirmware) {
  Crazyflie cf(PlatformConfig{});
  struct G {
    const char* name;
    double value;
  };
  const G gains[] = {
      {"pid_rate.roll_kp", 250},      {"pid_rate.roll_ki", 500},
      {"pid_rate.roll_kd", 2.5},      {"pid_rate.pitch_kp", 250},
      {"pid_rate.pitch_ki", 500},     {"pid_rate.pitch_kd", 2.5},
      {"pid_rate.yaw_kp", 120},       {"pid_rate.yaw_ki", 16.7},
      {"pid_rate.yaw_kd", 0},         {"pid_attitude.roll_kp", 6},
      {"pid_attitude.roll_ki", 3},    {"pid_attitude.roll_kd", 0},
      {"pid_attitude.pitch_kp", 6},   {"pid_attitude.pitch_ki", 3},
      {"pid_attitude.yaw_kp", 6},     {"pid_attitude.yaw_ki", 1},
      {"pid_attitude.yaw_kd", 0.35},  {"posCtlPid.xKp", 2},
      {"posCtlPid.xKi", 0},           {"posCtlPid.yKp", 2},
      {"posCtlPid.zKp", 2},           {"posCtlPid.zKi", 0.5},
      {"velCtlPid.vxKp", 25},         {"velCtlPid.vxKi", 1},
      {"velCtlPid.vyKp", 25},         {"velCtlPid.vyKi", 1},
      {"velCtlPid.vzKp", 25},         {"velCtlPid.vzKi", 15},
      {"velCtlPid.vzKd", 0},          {"posCtlPid.thrustBase", 36000},
      {"posCtlPid.thrustMin", 20000}, {"posCtlPid.rLimit", 20},
      {"posCtlPid.pLimit", 20},       {"posCtlPid.xVelMax", 1},
      {"posCtlPid.zVelMax", 1},       {"pid_rate.roll_kff", 0},
  };
  for (const auto& g : gains) {
    auto v = cf.param(g.name);
    ASSERT_TRUE(v.has_value()) << g.name;
    EXPECT_NEAR(*v, g.value, 1e-5) << g.name;
  }
  AttitudePid att;
  EXPECT_FLOAT_EQ(att.pidRollRate.iLimit, 33.3f);
  EXPECT_FLOAT_EQ(att.pidPitchRate.iLimit, 33.3f);
  EXPECT_FLOAT_EQ(att.pidYawRate.iLimit, 166.7f);
  EXPECT_FLOAT_EQ(att.pidRoll.iLimit, 20.0f);
  EXPECT_FLOAT_EQ(att.pidYaw.iLimit, 360.0f);
  EXPECT_FLOAT_EQ(att.pidRoll.dt, 1.0f / 500);
  PositionPid pos;
  EXPECT_FLOAT_EQ(pos.pidX.outputLimit, 1.1f);
  EXPECT_FLOAT_EQ(pos.pidZ.outputLimit, 1.1f);
  EXPECT_FLOAT_EQ(pos.pidVX.outputLimit, 22.0f);
  EXPECT_NEAR(pos.pidVZ.outputLimit, 32.7675f, 1e-4);
  EXPECT_FLOAT_EQ(pos.pidX.dt, 0.01f);
  EXPECT_TRUE(pos.pidX.enableDFilter);
  EXPECT_FLOAT_EQ(pos.pidVX.iLimit, 5000.0f);
}

TEST(AttitudePidLoop, RateOutputsSaturateAtInt16) {
  AttitudePid att;
  att.correct_rate(0, 0, 0, 1e6f, -1e6f, 1e6f);
  std::int16_t r, p, y;
  att.actuator_output(&r, &p, &y);
  EXPECT_EQ(r, 32767);
  EXPECT_EQ(p, -32767);
  EXPECT_EQ(y, 32767);
}

TEST(PositionPidLoop, TiltLimitedTo20DegAndThrustToMinimum) {
  PositionPid pos;
  state_t state;
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  sp.position.x = 100.0f;  // far ahead: ask for full forward tilt
  sp.position.z = -100.0f;
  float thrust = 0;
  attitude_t att;
  for (int i = 0; i < 10; ++i) pos.position_controller(&thrust, &att, &sp, &state);
  EXPECT_FLOAT_EQ(att.pitch, -20.0f);  // legacy sign: nose down for +x
  EXPECT_FLOAT_EQ(att.roll, 0.0f);
  EXPECT_FLOAT_EQ(thrust, 20000.0f);
  EXPECT_NEAR(pos.pidVX.desired, 1.1f, 1e-6);  // position loop output limit (posCtl.targetVX)
  EXPECT_EQ(sp.velocity.x, 0.0f);              // the setpoint is the caller's
}

TEST(PositionPidLoop, HoverThrustIsThrustBaseAtZeroError) {
  PositionPid pos;
  state_t state;
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  float thrust = 0;
  attitude_t att;
  pos.position_controller(&thrust, &att, &sp, &state);
  EXPECT_FLOAT_EQ(thrust, 36000.0f);
}

TEST(ControllerPidCascade, YawOutputNegatedAndPitchRateFromMinusGyroY) {
  ControllerPid c;
  c.init();
  setpoint_t sp;
  sp.mode.z = modeDisable;
  sp.thrust = 30000;
  sp.mode.yaw = modeVelocity;
  sensorData_t s;
  state_t st;
  control_t ctl;
  s.gyro.z = 10.0f;  // turning left faster than asked (0): yaw rate PID output negative
  s.gyro.y = 10.0f;  // nose going down: legacy pitch rate -10, PID asks for nose up (+)
  c.update(&ctl, &sp, &s, &st, 2);
  EXPECT_GT(ctl.yaw, 0);  // negated before mixing
  EXPECT_GT(ctl.pitch, 0);
  EXPECT_EQ(ctl.thrust, 30000);
}

TEST(ControllerPidCascade, ZeroThrustZeroesCommands) {
  ControllerPid c;
  c.init();
  setpoint_t sp;  // all disabled, thrust 0
  sensorData_t s;
  s.gyro.x = 50;
  state_t st;
  control_t ctl;
  c.update(&ctl, &sp, &s, &st, 2);
  EXPECT_EQ(ctl.thrust, 0);
  EXPECT_EQ(ctl.roll, 0);
  EXPECT_EQ(ctl.pitch, 0);
  EXPECT_EQ(ctl.yaw, 0);
}

}  // namespace
}  // namespace crazysim::fw
