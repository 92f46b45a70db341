#include "firmware/controller/controller_mellinger.h"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/crazyflie.h"
#include "tests/firmware/controller/controller_fixture.h"

namespace crazysim::fw {
namespace {

TEST(Mellinger, DefaultsOfTheRealFirmware) {
  Crazyflie cf{PlatformConfig{}};
  testing::expect_param_defaults(cf,
                                 {{"ctrlMel.massThrust", 132000},
                                  {"ctrlMel.kp_xy", 0.4},
                                  {"ctrlMel.kd_xy", 0.2},
                                  {"ctrlMel.ki_xy", 0.05},
                                  {"ctrlMel.i_range_xy", 2},
                                  {"ctrlMel.kp_z", 1.25},
                                  {"ctrlMel.kd_z", 0.4},
                                  {"ctrlMel.ki_z", 0.05},
                                  {"ctrlMel.i_range_z", 0.4},
                                  {"ctrlMel.kR_xy", 70000},
                                  {"ctrlMel.kw_xy", 20000},
                                  {"ctrlMel.ki_m_xy", 0},
                                  {"ctrlMel.kR_z", 60000},
                                  {"ctrlMel.kw_z", 12000},
                                  {"ctrlMel.ki_m_z", 500},
                                  {"ctrlMel.i_range_m_z", 1500},
                                  {"ctrlMel.kd_omega_rp", 200},
                                  {"ctrlMel.mass", 0.029}},
                                 1e-4);
}

TEST(Mellinger, HoverThrustAndSigns) {
  ControllerMellinger m;
  m.init();
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  sp.mode.yaw = modeAbs;
  state_t st;
  sensorData_t s;
  control_t c;
  m.update(&c, &sp, &s, &st, 2);
  EXPECT_NEAR(c.thrust, 132000.0f * 0.029f * 9.81f, 1.0f);  // CF_MASS
  EXPECT_EQ(c.roll, 0);
  EXPECT_EQ(c.pitch, 0);
  // Target ahead (+x): tilt nose down, which the legacy pitch command calls negative.
  sp.position.x = 0.5f;
  m.init();
  m.update(&c, &sp, &s, &st, 4);
  EXPECT_LT(c.pitch, 0);
  EXPECT_EQ(c.roll, 0);
  // Target to the left (+y): roll left (negative).
  sp.position.x = 0;
  sp.position.y = 0.5f;
  m.init();
  m.update(&c, &sp, &s, &st, 6);
  EXPECT_LT(c.roll, 0);
  // Yaw target +30 deg: positive torque about z, negated before mixing.
  sp.position.y = 0;
  sp.attitude.yaw = 30;
  m.init();
  m.update(&c, &sp, &s, &st, 8);
  EXPECT_LT(c.yaw, 0);
}

TEST(Mellinger, OutputsClampedAndZeroThrustResets) {
  ControllerMellinger m;
  m.init();
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  state_t st;
  sensorData_t s;
  s.gyro.x = 5000;  // spinning wildly
  control_t c;
  m.update(&c, &sp, &s, &st, 2);
  EXPECT_EQ(c.roll, -32000);
  sp.mode.z = modeDisable;  // thrust from the setpoint: 0
  sp.mode.x = sp.mode.y = modeDisable;
  m.update(&c, &sp, &s, &st, 4);
  EXPECT_EQ(c.thrust, 0);
  EXPECT_EQ(c.roll, 0);
  EXPECT_EQ(m.i_err_z, 0);
  // Runs at 500 Hz: odd ticks leave the output alone.
  c.roll = 123;
  m.update(&c, &sp, &s, &st, 5);
  EXPECT_EQ(c.roll, 123);
}

}  // namespace
}  // namespace crazysim::fw
