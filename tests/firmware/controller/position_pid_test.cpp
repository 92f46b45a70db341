// The PID position controller's yaw-aligned body frame (position_controller_pid.c):
// posCtl.bodyX/Y and bodyVX/VY are the state turned by the estimated yaw.
#include "firmware/controller/position_pid.h"

#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"

namespace crazysim::fw {
namespace {

struct Body {
  float bx, by, bvx, bvy;
};

Body body_at(float yaw_deg) {
  PositionPid pid;
  state_t state;
  state.position.x = 1.0f, state.position.y = 2.0f, state.position.z = 0.5f;
  state.velocity.x = 0.3f, state.velocity.y = -0.4f;
  state.attitude.yaw = yaw_deg;
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  float thrust = 0;
  attitude_t att;
  pid.position_controller(&thrust, &att, &sp, &state);
  return {pid.bodyX, pid.bodyY, pid.bodyVX, pid.bodyVY};
}

TEST(PositionPid, BodyFrameTurnsWithYaw) {
  const Body r0 = body_at(0);
  EXPECT_FLOAT_EQ(r0.bx, 1.0f);
  EXPECT_FLOAT_EQ(r0.by, 2.0f);
  EXPECT_FLOAT_EQ(r0.bvx, 0.3f);
  EXPECT_FLOAT_EQ(r0.bvy, -0.4f);
  // Facing +y (yaw 90 deg): world +y is body forward, world +x is body right (-y).
  const Body r90 = body_at(90);
  EXPECT_NEAR(r90.bx, 2.0f, 1e-6f);
  EXPECT_NEAR(r90.by, -1.0f, 1e-6f);
  EXPECT_NEAR(r90.bvx, -0.4f, 1e-6f);
  EXPECT_NEAR(r90.bvy, -0.3f, 1e-6f);
  // Any yaw: a rotation, so the lengths stay.
  const Body r = body_at(-37);
  EXPECT_NEAR(r.bx * r.bx + r.by * r.by, 5.0f, 1e-5f);
  EXPECT_NEAR(r.bvx * r.bvx + r.bvy * r.bvy, 0.25f, 1e-6f);
}

TEST(PositionPid, BodyValuesAreTheLogs) {
  Crazyflie cf{PlatformConfig{}};
  PositionPid& pid = cf.stack().controller_pid.position;
  pid.bodyX = 1.5f, pid.bodyY = -2.5f, pid.bodyVX = 0.25f, pid.bodyVY = -0.75f;
  EXPECT_EQ(*cf.log_value("posCtl.bodyX"), 1.5);
  EXPECT_EQ(*cf.log_value("posCtl.bodyY"), -2.5);
  EXPECT_EQ(*cf.log_value("posCtl.bodyVX"), 0.25);
  EXPECT_EQ(*cf.log_value("posCtl.bodyVY"), -0.75);
}

// posCtl.targetX/Y are the position PIDs' desired values: the setpoint turned into the same
// yaw-aligned frame as the state.
TEST(PositionPid, TargetsAreInTheBodyFrame) {
  Crazyflie cf{PlatformConfig{}};
  PositionPid& pid = cf.stack().controller_pid.position;
  state_t state;
  state.attitude.yaw = 90;
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  sp.position.x = 0.2f, sp.position.y = 0.4f, sp.position.z = 0.5f;
  float thrust = 0;
  attitude_t att;
  pid.position_controller(&thrust, &att, &sp, &state);
  EXPECT_NEAR(*cf.log_value("posCtl.targetX"), 0.4, 1e-6);
  EXPECT_NEAR(*cf.log_value("posCtl.targetY"), -0.2, 1e-6);
  EXPECT_NEAR(*cf.log_value("posCtl.targetZ"), 0.5, 1e-6);
  // The velocity the position loop asks for, in the same frame (P gain 2, at the origin).
  EXPECT_NEAR(*cf.log_value("posCtl.targetVX"), 0.8, 1e-5);
  EXPECT_NEAR(*cf.log_value("posCtl.targetVY"), -0.4, 1e-5);
}

}  // namespace
}  // namespace crazysim::fw
