#include "firmware/controller/controller_lee.h"

#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "tests/firmware/controller/controller_fixture.h"
#include "tests/firmware/controller/toy_flight.h"

namespace crazysim::fw {
namespace {

TEST(Lee, ParamsAndLogsOfTheRealFirmwareWithItsDefaults) {
  Crazyflie cf{PlatformConfig{}};
  testing::expect_param_defaults(
      cf,
      {{"ctrlLee.KR_x", 0.007},       {"ctrlLee.KR_y", 0.007},       {"ctrlLee.KR_z", 0.008},
       {"ctrlLee.KI_x", 0.03},        {"ctrlLee.KI_y", 0.03},        {"ctrlLee.KI_z", 0.03},
       {"ctrlLee.Kw_x", 0.00115},     {"ctrlLee.Kw_y", 0.00115},     {"ctrlLee.Kw_z", 0.002},
       {"ctrlLee.J_x", 16.571710e-6}, {"ctrlLee.J_y", 16.655602e-6}, {"ctrlLee.J_z", 29.261652e-6},
       {"ctrlLee.Kpos_Px", 7},        {"ctrlLee.Kpos_Py", 7},        {"ctrlLee.Kpos_Pz", 7},
       {"ctrlLee.Kpos_P_limit", 100}, {"ctrlLee.Kpos_Dx", 4},        {"ctrlLee.Kpos_Dy", 4},
       {"ctrlLee.Kpos_Dz", 4},        {"ctrlLee.Kpos_D_limit", 100}, {"ctrlLee.Kpos_Ix", 0},
       {"ctrlLee.Kpos_Iy", 0},        {"ctrlLee.Kpos_Iz", 0},        {"ctrlLee.Kpos_I_limit", 2},
       {"ctrlLee.mass", 0.029}},
      1e-9);
  const Registry& r = cf.registry();
  int params = 0, logs = 0;
  for (const ParamEntry& e : r.params()) params += e.group == "ctrlLee";
  for (const LogEntry& e : r.logs()) logs += e.group == "ctrlLee";
  EXPECT_EQ(params, 25);
  EXPECT_EQ(logs, 34);
  for (const char* n : {"ctrlLee.thrustSi", "ctrlLee.torquez", "ctrlLee.rpydz",
                        "ctrlLee.error_posx", "ctrlLee.omegarz"}) {
    EXPECT_GE(r.find_log(n), 0) << n;
  }
  // CF_MASS follows the platform (the thrust-upgrade kit is heavier).
  PlatformConfig upgrade;
  upgrade.props = Propellers::ThrustUpgrade;
  EXPECT_NEAR(*Crazyflie{upgrade}.param("ctrlLee.mass"), 0.0325, 1e-7);
}

TEST(Lee, HoverForceAndTorqueSigns) {
  ControllerLee c(0.029f, 0.48f);
  c.init();
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  sp.mode.yaw = modeAbs;
  state_t st;
  sensorData_t s;
  control_t out;
  c.update(&out, &sp, &s, &st, 2);
  EXPECT_EQ(out.controlMode, controlModeForceTorque);
  EXPECT_NEAR(out.thrustSi, 0.029f * 9.81f, 1e-5);
  EXPECT_NEAR(out.torqueX, 0, 1e-9);
  EXPECT_NEAR(out.torqueY, 0, 1e-9);
  // Target ahead (+x): pitch nose down, a positive torque about body y.
  sp.position.x = 0.5f;
  c.init();
  c.update(&out, &sp, &s, &st, 4);
  EXPECT_GT(out.torqueY, 0);
  // Target to the left (+y): roll left, a negative torque about body x.
  sp.position = {};
  sp.position.y = 0.5f;
  c.init();
  c.update(&out, &sp, &s, &st, 6);
  EXPECT_LT(out.torqueX, 0);
  // Yaw target +30 deg: a positive torque about z.
  sp.position = {};
  sp.attitude.yaw = 30;
  c.init();
  c.update(&out, &sp, &s, &st, 8);
  EXPECT_GT(out.torqueZ, 0);
  // Runs at 500 Hz.
  out.torqueZ = 123;
  c.update(&out, &sp, &s, &st, 9);
  EXPECT_EQ(out.torqueZ, 123);
  // Stopped (no thrust in a manual setpoint): zero force and torque, integrators reset.
  setpoint_t stop;
  c.update(&out, &stop, &s, &st, 10);
  EXPECT_EQ(out.thrustSi, 0);
  EXPECT_EQ(out.torqueX, 0);
  EXPECT_EQ(c.i_error_att.z, 0);
}

// Noise-free toy quad with motion capture (exact here: hold within 0.1 mm, go_to 0.2 mm).
TEST(Lee, ToyQuadTakeoffHoldGoToLand) {
  testing::expect_flies_toy_plan(testing::toy_flight(ControllerTypeLee), "Lee", 0.005, 0.01);
}

}  // namespace
}  // namespace crazysim::fw
