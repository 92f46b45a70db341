#include "firmware/controller/controller_indi.h"

#include <gtest/gtest.h>

#include <string>

#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "tests/firmware/controller/controller_fixture.h"
#include "tests/firmware/controller/toy_flight.h"

namespace crazysim::fw {
namespace {

TEST(Indi, ParamsAndLogsOfTheRealFirmwareWithItsDefaults) {
  Crazyflie cf{PlatformConfig{}};
  testing::expect_param_defaults(
      cf, {{"ctrlINDI.thrust_threshold", 300}, {"ctrlINDI.bound_ctrl_input", 32000},
           {"ctrlINDI.g1_p", 0.0066146},       {"ctrlINDI.g1_q", 0.0052125},
           {"ctrlINDI.g1_r", 0.001497},        {"ctrlINDI.g2", 0.000043475},
           {"ctrlINDI.ref_err_p", 5},          {"ctrlINDI.ref_err_q", 5},
           {"ctrlINDI.ref_err_r", 5},          {"ctrlINDI.ref_rate_p", 24},
           {"ctrlINDI.ref_rate_q", 24},        {"ctrlINDI.ref_rate_r", 24},
           {"ctrlINDI.act_dyn_p", 0.03149},    {"ctrlINDI.act_dyn_q", 0.03149},
           {"ctrlINDI.act_dyn_r", 0.03149},    {"ctrlINDI.filt_cutoff", 8},
           {"ctrlINDI.filt_cutoff_r", 8},      {"ctrlINDI.outerLoopActive", 1},
           {"posCtrlIndi.K_xi_x", 1},          {"posCtrlIndi.K_xi_y", 1},
           {"posCtrlIndi.K_xi_z", 1},          {"posCtrlIndi.K_dxi_x", 5},
           {"posCtrlIndi.K_dxi_y", 5},         {"posCtrlIndi.K_dxi_z", 5},
           {"posCtrlIndi.pq_clamping", 10}},
      1e-7);
  const Registry& r = cf.registry();
  EXPECT_EQ(r.params()[static_cast<std::size_t>(r.find_param("ctrlINDI.outerLoopActive"))].type,
            VarType::Uint8);
  EXPECT_EQ(r.params()[static_cast<std::size_t>(r.find_param("ctrlINDI.g2"))].type, VarType::Float);
  // The 28 + 38 float logs of controller_indi.c and position_controller_indi.c.
  int indi_logs = 0, outer_logs = 0;
  for (const LogEntry& e : r.logs()) {
    if (e.group == "ctrlINDI") ++indi_logs;
    if (e.group == "posCtrlIndi") ++outer_logs;
    if (e.group == "ctrlINDI" || e.group == "posCtrlIndi") {
      EXPECT_EQ(e.type, VarType::Float);
    }
  }
  EXPECT_EQ(indi_logs, 28);
  EXPECT_EQ(outer_logs, 38);
  for (const char* n :
       {"ctrlINDI.rate_d[0]", "ctrlINDI.Omega_f_r", "ctrlINDI.n_r", "posCtrlIndi.T_incremented",
        "posCtrlIndi.cmd_theta", "posCtrlIndi.accFT_z"}) {
    EXPECT_GE(r.find_log(n), 0) << n;
  }
}

// Attitude mode (as a manual pilot): the sign of each command follows the error, in the
// legacy mixer's convention; below the thrust threshold nothing is commanded.
TEST(Indi, AttitudeModeSignsAndThrustThreshold) {
  AttitudePid att;
  PositionPid pos;
  ControllerIndi c(att, pos);
  c.init();
  setpoint_t sp;  // x, y, z disabled: roll/pitch angles and thrust from the setpoint
  sp.thrust = 30000;
  sp.mode.yaw = modeAbs;
  sp.attitude.roll = 10;  // deg, roll right
  state_t st;
  sensorData_t s;
  control_t out;
  for (std::uint32_t t = 2; t <= 20; t += 2) c.update(&out, &sp, &s, &st, t);
  EXPECT_EQ(out.controlMode, controlModeLegacy);
  EXPECT_FLOAT_EQ(out.thrust, 30000);
  EXPECT_GT(out.roll, 0);  // as the PID: positive roll error, positive roll command
  EXPECT_EQ(out.pitch, 0);
  EXPECT_EQ(out.yaw, 0);
  sp.attitude.roll = 0;
  sp.attitude.pitch = 10;  // legacy: nose up
  c.init();
  for (std::uint32_t t = 22; t <= 40; t += 2) c.update(&out, &sp, &s, &st, t);
  EXPECT_GT(out.pitch, 0);
  sp.attitude.pitch = 0;
  sp.attitude.yaw = 20;  // ENU: turn left; INDI works in NED, so the command is negative
  c.init();
  for (std::uint32_t t = 42; t <= 60; t += 2) c.update(&out, &sp, &s, &st, t);
  EXPECT_LT(out.yaw, 0);
  sp.thrust = 200;  // below ctrlINDI.thrust_threshold: the increments are cleared
  c.update(&out, &sp, &s, &st, 62);
  EXPECT_EQ(out.roll, 0);
  EXPECT_EQ(out.pitch, 0);
  EXPECT_EQ(out.yaw, 0);
  EXPECT_FLOAT_EQ(out.thrust, 200);
}

// On the toy quad with motion capture: take off, hold, go_to, land (noise-free, so the
// numbers are exact for this build: hold within 0.3 cm, go_to 1.9 cm off after 4 s).
TEST(Indi, ToyQuadTakeoffHoldGoToLand) {
  testing::expect_flies_toy_plan(testing::toy_flight(ControllerTypeINDI), "INDI", 0.01, 0.03);
}

// ctrlINDI.outerLoopActive = 0: the PID position loop at 100 Hz feeds the inner loop. As on
// the real firmware it writes degrees where the inner loop reads radians: a vertical
// takeoff works (its thrust is PWM counts either way, zero angles are zero in any unit),
// but the first horizontal error asks 57 times the tilt and the drone goes down.
TEST(Indi, OuterLoopOffUsesThePidPositionLoopInDegrees) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  Crazyflie cf{config};
  ASSERT_TRUE(cf.set_param("stabilizer.controller", 3));
  ASSERT_TRUE(cf.set_param("ctrlINDI.outerLoopActive", 0));
  testing::ToyQuad quad;
  testing::fly(cf, quad, 1000, 10);
  cf.receive(testing::takeoff_or_land(7, 1.0f, 2.0f));
  testing::fly(cf, quad, 5000, 10);
  EXPECT_NEAR(quad.p[2], 1.0, 0.1);                            // measured 1.06 m
  EXPECT_EQ(*cf.log_value("posCtrlIndi.T_incremented"), 0.0);  // the outer loop never ran
  cf.receive(testing::go_to(0.5f, -0.3f, 1.0f, 2.0f));
  testing::fly(cf, quad, 2000, 10);
  EXPECT_LT(quad.p[2], 0.1);  // measured: on the ground 1.5 s after the go_to
}

}  // namespace
}  // namespace crazysim::fw
