#include "firmware/controller/controller_brescianini.h"

#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "tests/firmware/controller/controller_fixture.h"
#include "tests/firmware/controller/toy_flight.h"

namespace crazysim::fw {
namespace {

TEST(Brescianini, ParamsOfTheRealFirmwareWithItsDefaults) {
  Crazyflie cf{PlatformConfig{}};
  testing::expect_param_defaults(cf,
                                 {{"ctrlAtt.tau_xy", 0.3},
                                  {"ctrlAtt.zeta_xy", 0.85},
                                  {"ctrlAtt.tau_z", 0.3},
                                  {"ctrlAtt.zeta_z", 0.85},
                                  {"ctrlAtt.tau_rp", 0.25},
                                  {"ctrlAtt.mixing_factor", 1.0},
                                  {"ctrlAtt.coll_fairness", 0.25}},
                                 1e-7);
  int params = 0, logs = 0;
  for (const ParamEntry& e : cf.registry().params()) params += e.group == "ctrlAtt";
  for (const LogEntry& e : cf.registry().logs()) logs += e.group == "ctrlAtt";
  EXPECT_EQ(params, 7);  // the rest of its tuning is commented out of the real TOC
  EXPECT_EQ(logs, 0);    // and it registers no log group
}

TEST(Brescianini, HoverForceRateLoopAtOneKilohertzAndSigns) {
  ControllerBrescianini c(0.029f);
  c.init();
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  sp.mode.yaw = modeAbs;
  state_t st;
  sensorData_t s;
  control_t out;
  c.update(&out, &sp, &s, &st, 10);  // a 100 Hz tick: the attitude part runs
  EXPECT_EQ(out.controlMode, controlModeForceTorque);
  EXPECT_NEAR(out.thrustSi, 0.029f * 9.81f, 1e-5);
  EXPECT_NEAR(out.torqueX, 0, 1e-9);
  // The rate loop runs every tick: a measured roll rate is opposed at once.
  s.gyro.x = 10;  // deg/s
  c.update(&out, &sp, &s, &st, 11);
  EXPECT_LT(out.torqueX, 0);
  s.gyro.x = 0;
  // Target ahead (+x): pitch nose down, a positive torque about body y.
  sp.position.x = 0.5f;
  c.update(&out, &sp, &s, &st, 20);
  EXPECT_GT(out.torqueY, 0);
  // Target to the left (+y): a negative torque about body x.
  sp.position = {};
  sp.position.y = 0.5f;
  c.update(&out, &sp, &s, &st, 30);
  EXPECT_LT(out.torqueX, 0);
  // Yaw target +30 deg: positive torque about z.
  sp.position = {};
  sp.attitude.yaw = 30;
  c.update(&out, &sp, &s, &st, 40);
  EXPECT_GT(out.torqueZ, 0);
  // No thrust requested (z disabled): zero force and torque.
  setpoint_t stop;
  c.update(&out, &stop, &s, &st, 41);
  EXPECT_EQ(out.thrustSi, 0);
  EXPECT_EQ(out.torqueZ, 0);
}

// Past the collective limit (18 m/s^2) the request shrinks, z keeping 75 % of its share.
TEST(Brescianini, ThrustReductionAtTheCollectiveLimit) {
  ControllerBrescianini c(0.029f);
  setpoint_t sp;
  sp.mode.x = sp.mode.y = sp.mode.z = modeAbs;
  sp.position.z = 5;  // 5 m below the target: far more than the limit asks
  state_t st;
  sensorData_t s;
  control_t out;
  c.update(&out, &sp, &s, &st, 10);
  EXPECT_NEAR(c.control_thrust, c.coll_max, 1e-4);
  EXPECT_NEAR(out.thrustSi, c.coll_max * 0.029f, 1e-5);
}

// Noise-free toy quad with motion capture (exact here: hold within 0.1 mm, go_to 3.6 mm).
TEST(Brescianini, ToyQuadTakeoffHoldGoToLand) {
  testing::expect_flies_toy_plan(testing::toy_flight(ControllerTypeBrescianini), "Brescianini",
                                 0.005, 0.01);
}

}  // namespace
}  // namespace crazysim::fw
