// controller_mellinger.c of the vendored release against crazysim's ControllerMellinger, on
// the same inputs: every setpoint kind the commanders produce (position, velocity,
// attitude, rate, quaternion; zero thrust among them), sequences of 20 ticks that wander
// from a random start (fixed seed), the controller switched in again now and then.
// Thrust, the desired z axis (ctrlMel.zdx/zdy/zdz) and the position integrals
// (ctrlMel.i_err_*) are the same arithmetic: bit-exact. The moments differ by at most one
// count: the real eR is Mathematica's expansion in the quaternion, crazysim's the matrix
// form vee(Rd^T R - R^T Rd) it expands (a few ulp apart before the gains of 70000).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "firmware/controller/controller_mellinger.h"
#include "tests/firmware/differential/inputs.h"
#include "tests/firmware/differential/real_firmware.h"
#include "tests/firmware/differential/real_types.h"

namespace crazysim::test {
namespace {

using fw::control_t;
using fw::ControllerMellinger;

struct RealMellingerFns {
  RealInitFn init;
  RealControllerFn update;
};

RealMellingerFns functions(const RealFirmware& fw) {
  return {fw.function<RealInitFn>("controllerMellingerFirmwareInit"),
          fw.function<RealControllerFn>("controllerMellingerFirmware")};
}

TEST(RealMellinger, EverySetpointKindAgrees) {
  REAL_FIRMWARE(fw);
  const auto real = functions(*fw);
  ASSERT_NE(real.init, nullptr);
  ASSERT_NE(real.update, nullptr);
  // The attitude integral (ki_m_xy 0 by default) on, so that it is compared too.
  fw->set_param_float("ctrlMel.ki_m_xy", 300.0f);
  ControllerMellinger mine;
  mine.ki_m_xy = 300.0f;
  real.init();
  mine.init();

  Wander w(22);
  control_t rc, mc;
  MaxDiff thrust, moment, zd, i_err, logs;
  int compared = 0, nonzero = 0;
  std::uint32_t tick = 1;
  for (int segment = 0; segment < 400; ++segment) {
    const auto kind = static_cast<SetpointKind>(w.integer(0, int(SetpointKind::Count) - 1));
    const float t = w.integer(0, 6) == 0 ? 0.0f : w.uniform(5000, 60000);
    const fw::setpoint_t sp = w.setpoint(kind, t);
    const RealSetpoint rsp = to_real(sp);
    if (segment % 25 == 24) {  // switched away and back: controllerInit
      real.init();
      mine.init();
    }
    for (int i = 0; i < 20; ++i, ++tick) {
      w.step(segment % 10 == 0 && i == 0);
      const fw::state_t st = w.state();
      const fw::sensorData_t se = w.sensors();
      real.update(&rc, &rsp, &se, &st, tick);
      fw::setpoint_t msp = sp;
      mine.update(&mc, &msp, &se, &st, tick);
      const std::string at = std::string(kind_name(kind)) + " segment " + std::to_string(segment) +
                             " tick " + std::to_string(tick);
      thrust.add(rc.thrust, mc.thrust, at);
      moment.add(rc.roll, mc.roll, at + " roll");
      moment.add(rc.pitch, mc.pitch, at + " pitch");
      moment.add(rc.yaw, mc.yaw, at + " yaw");
      zd.add(fw->log_float("ctrlMel.zdx"), mine.zdx, at + " zdx");
      zd.add(fw->log_float("ctrlMel.zdy"), mine.zdy, at + " zdy");
      zd.add(fw->log_float("ctrlMel.zdz"), mine.zdz, at + " zdz");
      i_err.add(fw->log_float("ctrlMel.i_err_x"), mine.i_err_x, at + " i_err_x");
      i_err.add(fw->log_float("ctrlMel.i_err_y"), mine.i_err_y, at + " i_err_y");
      i_err.add(fw->log_float("ctrlMel.i_err_z"), mine.i_err_z, at + " i_err_z");
      logs.add(fw->log_float("ctrlMel.cmd_thrust"), mine.cmd_thrust, at + " cmd_thrust");
      logs.add(fw->log_float("ctrlMel.cmd_roll"), mine.cmd_roll, at + " cmd_roll");
      logs.add(fw->log_float("ctrlMel.r_pitch"), mine.r_pitch, at + " r_pitch");
      logs.add(fw->log_float("ctrlMel.accelz"), mine.accelz, at + " accelz");
      ASSERT_EQ(msp.position.x, sp.position.x);  // the setpoint is the caller's (const there)
      ++compared;
      nonzero += rc.roll != 0;
    }
  }
  std::cout << compared << " ticks (" << nonzero << " with a roll command); max differences: "
            << "thrust " << thrust.value << ", moments " << moment.value << " (" << moment.where
            << "), zd " << zd.value << ", i_err " << i_err.value << ", logs " << logs.value << "\n";
  EXPECT_EQ(thrust.value, 0) << thrust.where;
  EXPECT_LE(moment.value, 1) << moment.where;
  EXPECT_EQ(zd.value, 0) << zd.where;
  EXPECT_EQ(i_err.value, 0) << i_err.where;
  EXPECT_LE(logs.value, 1) << logs.where;
  EXPECT_GT(nonzero, compared / 4);
}

// The angular-velocity D term: the real prev_omega starts at 0 (static storage) and is
// never cleared, neither by controllerMellingerInit nor by the zero-thrust reset, so the
// first tick already differentiates against 0 and a switch back differentiates against the
// rate of the last tick it ran.
TEST(RealMellinger, FirstDerivativeTermAndItsMemory) {
  REAL_FIRMWARE(fw);
  const auto real = functions(*fw);
  ASSERT_NE(real.update, nullptr);
  real.init();
  ControllerMellinger mine;
  mine.init();
  // Level at the setpoint, turning slowly: only the rate terms act.
  fw::state_t st;
  st.position.z = 1;
  fw::sensorData_t se;
  se.acc.z = 1;
  se.gyro = {4, -3, 1};
  fw::setpoint_t sp;
  sp.position.z = 1;
  sp.mode.x = sp.mode.y = sp.mode.z = sp.mode.yaw = fw::modeAbs;
  RealSetpoint rsp = to_real(sp);
  control_t rc, mc;
  // Tick 2 (500 Hz: even ticks run).
  real.update(&rc, &rsp, &se, &st, 2);
  mine.update(&mc, &sp, &se, &st, 2);
  EXPECT_NEAR(rc.roll, mc.roll, 1);
  EXPECT_NEAR(rc.pitch, mc.pitch, 1);
  // kd_omega_rp 200 times -4 deg/s in rad over 2 ms: about -7000 counts of the roll moment.
  ControllerMellinger no_d;
  no_d.kd_omega_rp = 0;
  no_d.init();
  control_t nc;
  no_d.update(&nc, &sp, &se, &st, 2);
  EXPECT_LT(rc.roll - nc.roll, -6000);
  EXPECT_GT(rc.roll - nc.roll, -8000);
  // Switched away, the drone turns; switched back, the D term sees the whole change.
  real.init();
  mine.init();
  se.gyro = {-6, 2, 0};
  real.update(&rc, &rsp, &se, &st, 4);
  mine.update(&mc, &sp, &se, &st, 4);
  EXPECT_NEAR(rc.roll, mc.roll, 1);
  EXPECT_NEAR(rc.pitch, mc.pitch, 1);
  // Zero thrust resets the integrals, not the D term's memory.
  fw::setpoint_t off;
  off.mode.roll = off.mode.pitch = fw::modeAbs;
  off.mode.yaw = fw::modeVelocity;
  RealSetpoint roff = to_real(off);
  real.update(&rc, &roff, &se, &st, 6);
  mine.update(&mc, &off, &se, &st, 6);
  EXPECT_EQ(rc.roll, 0);
  EXPECT_EQ(mc.roll, 0);
  se.gyro = {3, 3, 3};
  real.update(&rc, &rsp, &se, &st, 8);
  mine.update(&mc, &sp, &se, &st, 8);
  EXPECT_NEAR(rc.roll, mc.roll, 1);
  EXPECT_NEAR(rc.pitch, mc.pitch, 1);
  EXPECT_NEAR(rc.yaw, mc.yaw, 1);
}

}  // namespace
}  // namespace crazysim::test
