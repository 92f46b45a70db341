#include "firmware/stack.h"

#include <gtest/gtest.h>

#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/rate.h"

namespace crazysim::fw {
namespace {

using S = StabilizerStage;

std::vector<S> trace_of(const Stack& s) {
  return std::vector<S>(s.last_trace(), s.last_trace() + s.last_trace_size());
}

TEST(RateDivisions, RealRateDoExecute) {
  int att = 0, pos = 0, sup = 0, est = 0;
  for (std::uint32_t t = 1; t <= 1000; ++t) {
    att += rate_do_execute(kAttitudeRateHz, t);
    pos += rate_do_execute(kPositionRateHz, t);
    sup += rate_do_execute(kSupervisorRateHz, t);
    est += rate_do_execute(kRate250Hz, t);
  }
  EXPECT_EQ(att, 500);
  EXPECT_EQ(pos, 100);
  EXPECT_EQ(sup, 25);
  EXPECT_EQ(est, 250);
  EXPECT_TRUE(rate_do_execute(kPositionRateHz, 10));
  EXPECT_FALSE(rate_do_execute(kPositionRateHz, 15));
  EXPECT_TRUE(rate_do_execute(kAttitudeRateHz, 2));
  EXPECT_FALSE(rate_do_execute(kAttitudeRateHz, 3));
}

TEST(StabilizerLoop, StepOrderBeforeAndAfterCanFly) {
  Stack stack{PlatformConfig{}};
  SensorInput in;
  stack.tick(in);  // step 1: the supervisor has not yet run, canFly is false
  EXPECT_EQ(trace_of(stack),
            (std::vector<S>{S::SensorsAcquire, S::ApplySwitch, S::Estimator, S::SupervisorCanFly,
                            S::CommanderGetSetpoint, S::SupervisorUpdate, S::SupervisorOverride,
                            S::Controller, S::MotorsStop}));
  while (stack.tick_count() < 199) stack.tick(in);
  stack.tick(in);  // step 200: ready to fly (from step 160), the 100 Hz commander runs
  EXPECT_EQ(trace_of(stack),
            (std::vector<S>{S::SensorsAcquire, S::ApplySwitch, S::Estimator, S::SupervisorCanFly,
                            S::HighLevelCommander, S::CommanderGetSetpoint, S::SupervisorUpdate,
                            S::SupervisorOverride, S::Controller, S::PowerDistribution,
                            S::BatteryCompensation, S::Cap}));
}

TEST(StabilizerLoop, HighLevelCommanderAt100HzSupervisorAt25Hz) {
  Stack stack{PlatformConfig{}};
  SensorInput in;
  int hlc_runs = 0;
  std::uint32_t first_can_fly_step = 0;
  for (int i = 0; i < 1000; ++i) {
    const bool before = stack.supervisor.can_fly();
    stack.tick(in);
    const std::uint32_t step = stack.tick_count();  // the step just run
    if (!before && stack.supervisor.can_fly() && first_can_fly_step == 0) {
      first_can_fly_step = step;
    }
    for (int k = 0; k < stack.last_trace_size(); ++k) {
      if (stack.last_trace()[k] == S::HighLevelCommander) {
        ++hlc_runs;
        EXPECT_EQ(step % 10, 0u);
      }
    }
  }
  // The supervisor's state changes only on its 25 Hz ticks (every 40 ms).
  EXPECT_EQ(first_can_fly_step % 40, 0u);
  EXPECT_GT(first_can_fly_step, 0u);
  // canFly from then on: the high-level commander ran on every 10th tick after it.
  EXPECT_EQ(hlc_runs, static_cast<int>((1000 - first_can_fly_step) / 10));
}

TEST(StabilizerLoop, IdleOnTheGroundMotorsOff) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  for (int i = 0; i < 500; ++i) cf.tick(in);
  for (auto m : cf.motor_pwm()) EXPECT_EQ(m, 0);
  EXPECT_EQ(*cf.log_value("motor.m1"), 0);
  EXPECT_NEAR(*cf.log_value("pm.vbat"), 4.2, 1e-5);
}

TEST(StabilizerLoop, RtStabCountsLoopRuns) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  for (int i = 0; i < 500; ++i) cf.tick(in);
  EXPECT_EQ(*cf.log_value("stabilizer.rtStab"), 0.0);  // the first 500 ms window is not over
  for (int i = 0; i < 1500; ++i) cf.tick(in);
  EXPECT_NEAR(*cf.log_value("stabilizer.rtStab"), 1000.0, 0.01);  // one run per 1 kHz tick
  // No MCU: a tick takes no simulated time from the sensor sample to the motors.
  EXPECT_EQ(*cf.log_value("stabilizer.intToOut"), 0.0);
}

// controller.ctr_yaw is the yaw command the controller hands to the motors (control.yaw).
TEST(StabilizerLoop, CtrYawIsTheYawCommand) {
  for (float yaw_deg : {30.0f, -30.0f}) {
    Crazyflie cf{PlatformConfig{}};
    SensorInput in;
    in.acc_g[2] = 1.0f;
    for (int i = 0; i < 200; ++i) cf.tick(in);  // ready to fly from step 160
    setpoint_t sp;
    sp.mode.z = modeDisable;
    sp.thrust = 30000;
    sp.mode.roll = sp.mode.pitch = sp.mode.yaw = modeAbs;
    sp.attitude.yaw = yaw_deg;
    for (int i = 0; i < 10; ++i) {
      cf.stack().set_setpoint(sp, kCommanderPriorityCrtp);
      cf.tick(in);
    }
    const double ctr_yaw = *cf.log_value("controller.ctr_yaw");
    EXPECT_EQ(ctr_yaw, cf.stack().control.yaw);
    EXPECT_EQ(ctr_yaw, *cf.log_value("controller.cmd_yaw"));
    // The legacy command's sign: a turn to the left (positive yaw) is a negative command.
    if (yaw_deg > 0)
      EXPECT_LT(ctr_yaw, -1000.0);
    else
      EXPECT_GT(ctr_yaw, 1000.0);
  }
}

TEST(Registry, NamesTypesAndReadOnly) {
  Crazyflie cf{PlatformConfig{}};
  EXPECT_EQ(*cf.param("stabilizer.controller"), 1);
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 1);  // no flow deck: complementary
  EXPECT_TRUE(cf.set_param("posCtlPid.thrustBase", 38000));
  EXPECT_EQ(*cf.param("posCtlPid.thrustBase"), 38000);
  EXPECT_FALSE(cf.param("no.such").has_value());
  EXPECT_FALSE(cf.set_param("no.such", 1));
  for (const char* n : {"stateEstimate.x", "stateEstimate.y", "stateEstimate.z", "ctrltarget.x",
                        "ctrltarget.y", "ctrltarget.z", "motor.m1", "motor.m2", "motor.m3",
                        "motor.m4", "pm.vbat", "supervisor.info", "controller.cmd_thrust"}) {
    EXPECT_TRUE(cf.log_value(n).has_value()) << n;
  }
  PlatformConfig flow;
  flow.flow_deck = true;
  Crazyflie cf2{flow};
  EXPECT_EQ(*cf2.param("stabilizer.estimator"), 2);
}

}  // namespace
}  // namespace crazysim::fw
