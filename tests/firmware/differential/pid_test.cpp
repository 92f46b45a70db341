// controller_pid.c, attitude_pid_controller.c and position_controller_pid.c of the vendored
// release against crazysim's ControllerPid, on the same inputs: every setpoint kind,
// sequences of 20 ticks wandering from a random start (fixed seed), zero thrust now and
// then, the controller switched in again (controllerPidInit) now and then. The same
// arithmetic: outputs and logs bit-exact.
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>

#include "firmware/controller/controller_pid.h"
#include "tests/firmware/differential/inputs.h"
#include "tests/firmware/differential/real_firmware.h"
#include "tests/firmware/differential/real_types.h"

namespace crazysim::test {
namespace {

using fw::control_t;
using fw::ControllerPid;

// The logs compared, and crazysim's variable behind each.
std::vector<std::pair<std::string, const float*>> compared_logs(const ControllerPid& c) {
  const auto& p = c.position;
  return {{"controller.cmd_thrust", &c.cmd_thrust},
          {"controller.cmd_roll", &c.cmd_roll},
          {"controller.cmd_pitch", &c.cmd_pitch},
          {"controller.cmd_yaw", &c.cmd_yaw},
          {"controller.r_pitch", &c.r_pitch},
          {"controller.actuatorThrust", &c.actuatorThrust},
          {"controller.roll", &c.attitudeDesired.roll},
          {"controller.pitch", &c.attitudeDesired.pitch},
          {"controller.yaw", &c.attitudeDesired.yaw},
          {"controller.rollRate", &c.rateDesired.roll},
          {"controller.pitchRate", &c.rateDesired.pitch},
          {"controller.yawRate", &c.rateDesired.yaw},
          {"posCtl.targetVX", &p.pidVX.desired},
          {"posCtl.targetVY", &p.pidVY.desired},
          {"posCtl.targetVZ", &p.pidVZ.desired},
          {"posCtl.targetX", &p.pidX.desired},
          {"posCtl.targetZ", &p.pidZ.desired},
          {"posCtl.bodyVX", &p.bodyVX},
          {"posCtl.bodyY", &p.bodyY},
          {"posCtl.Xp", &p.pidX.outP},
          {"posCtl.Zi", &p.pidZ.outI},
          {"posCtl.VXd", &p.pidVX.outD},
          {"posCtl.VYi", &p.pidVY.outI},
          {"posCtl.VZi", &p.pidVZ.outI},
          {"posCtl.VZd", &p.pidVZ.outD},
          {"pid_attitude.roll_outI", &c.attitude.pidRoll.outI},
          {"pid_attitude.pitch_outI", &c.attitude.pidPitch.outI},
          {"pid_attitude.yaw_outD", &c.attitude.pidYaw.outD},
          {"pid_rate.roll_outD", &c.attitude.pidRollRate.outD},
          {"pid_rate.pitch_outI", &c.attitude.pidPitchRate.outI},
          {"pid_rate.yaw_outI", &c.attitude.pidYawRate.outI}};
}

struct RealPidFns {
  RealInitFn init;
  RealControllerFn update;
};

RealPidFns functions(const RealFirmware& fw) {
  return {fw.function<RealInitFn>("controllerPidInit"),
          fw.function<RealControllerFn>("controllerPid")};
}

bool same_bytes(const fw::setpoint_t& a, const fw::setpoint_t& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(RealPid, EverySetpointKindAgrees) {
  REAL_FIRMWARE(fw);
  const auto real = functions(*fw);
  ASSERT_NE(real.init, nullptr);
  ASSERT_NE(real.update, nullptr);
  real.init();
  ControllerPid mine;
  mine.init();
  const auto logs = compared_logs(mine);
  for (const auto& [name, _] : logs) ASSERT_NE(fw->log(name), nullptr) << name;

  Wander w(3);
  control_t rc, mc;
  MaxDiff outputs, log_diff;
  int runs = 0, nonzero = 0;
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
      outputs.add(rc.thrust, mc.thrust, at + " thrust");
      outputs.add(rc.roll, mc.roll, at + " roll");
      outputs.add(rc.pitch, mc.pitch, at + " pitch");
      outputs.add(rc.yaw, mc.yaw, at + " yaw");
      for (const auto& [name, mine_value] : logs) {
        log_diff.add(fw->log_float(name), *mine_value, at + " " + name);
      }
      // The setpoint is const there: ctrltarget.* logs the commander's setpoint.
      ASSERT_TRUE(same_bytes(msp, sp)) << at << ": the controller changed the setpoint";
      ++runs;
      nonzero += rc.roll != 0;
    }
  }
  std::cout << runs << " ticks (" << nonzero << " with a roll command); max differences: "
            << "outputs " << outputs.value << " (" << outputs.where << "), logs " << log_diff.value
            << " (" << log_diff.where << ")\n";
  EXPECT_EQ(outputs.value, 0) << outputs.where;
  EXPECT_EQ(log_diff.value, 0) << log_diff.where;
  EXPECT_GT(nonzero, runs / 4);
}

// Zero thrust: the commands and their logs are zeroed, the attitude targets reset to the
// state (roll, pitch and the yaw rate mode's yaw), every loop restarted.
TEST(RealPid, ZeroThrustResetsTheTargetsToTheState) {
  REAL_FIRMWARE(fw);
  const auto real = functions(*fw);
  real.init();
  ControllerPid mine;
  mine.init();
  Wander w(9);
  w.step(true);
  fw::state_t st = w.state();
  fw::sensorData_t se = w.sensors();
  control_t rc, mc;
  fw::setpoint_t fly = w.setpoint(SetpointKind::Attitude, 40000);
  RealSetpoint rfly = to_real(fly);
  for (std::uint32_t tick = 1; tick <= 10; ++tick) {
    real.update(&rc, &rfly, &se, &st, tick);
    mine.update(&mc, &fly, &se, &st, tick);
  }
  ASSERT_NE(mine.cmd_roll, 0);
  fw::setpoint_t off = fly;
  off.thrust = 0;
  RealSetpoint roff = to_real(off);
  w.step(true);
  st = w.state();
  real.update(&rc, &roff, &se, &st, 12);
  mine.update(&mc, &off, &se, &st, 12);
  EXPECT_EQ(fw->log_float("controller.cmd_roll"), 0);
  EXPECT_EQ(mine.cmd_roll, 0);
  EXPECT_EQ(mine.cmd_thrust, 0);
  EXPECT_EQ(fw->log_float("controller.roll"), st.attitude.roll);
  EXPECT_EQ(mine.attitudeDesired.roll, st.attitude.roll);
  EXPECT_EQ(mine.attitudeDesired.pitch, st.attitude.pitch);
  EXPECT_EQ(mine.attitudeDesired.yaw, st.attitude.yaw);
  EXPECT_EQ(fw->log_float("controller.pitch"), mine.attitudeDesired.pitch);
  EXPECT_EQ(fw->log_float("controller.yaw"), mine.attitudeDesired.yaw);
}

// Rate mode on roll and pitch: the rate setpoint replaces the attitude loop's output, but
// the attitude loop still runs and integrates (the real one does not clear it).
TEST(RealPid, RateModeKeepsTheAttitudeIntegrators) {
  REAL_FIRMWARE(fw);
  const auto real = functions(*fw);
  real.init();
  ControllerPid mine;
  mine.init();
  fw::state_t st;
  st.attitude.roll = 5;
  st.attitude.pitch = -3;
  fw::sensorData_t se;
  fw::setpoint_t sp;
  sp.mode.roll = sp.mode.pitch = sp.mode.yaw = fw::modeVelocity;
  sp.thrust = 30000;
  RealSetpoint rsp = to_real(sp);
  control_t rc, mc;
  for (std::uint32_t tick = 1; tick <= 100; ++tick) {
    real.update(&rc, &rsp, &se, &st, tick);
    mine.update(&mc, &sp, &se, &st, tick);
  }
  EXPECT_NE(fw->log_float("pid_attitude.roll_outI"), 0);
  EXPECT_EQ(mine.attitude.pidRoll.outI, fw->log_float("pid_attitude.roll_outI"));
  EXPECT_EQ(mine.attitude.pidPitch.outI, fw->log_float("pid_attitude.pitch_outI"));
}

}  // namespace
}  // namespace crazysim::test
