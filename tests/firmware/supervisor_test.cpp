#include "firmware/supervisor.h"

#include <gtest/gtest.h>

#include <cstring>

#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"
#include "tests/firmware/toy_quad.h"

namespace crazysim::fw {
namespace {

using testing::exchange;
using testing::fly;
using testing::Pack;
using testing::payload;
using testing::takeoff_or_land;
using testing::ToyQuad;

constexpr SupervisorConditionBits cb(SupervisorCondition c) { return supervisor_cb(c); }
constexpr SupervisorConditionBits kArmed = cb(supervisorConditionArmed);
constexpr SupervisorConditionBits kFlying = cb(supervisorConditionIsFlying);
constexpr SupervisorConditionBits kTumbled = cb(supervisorConditionIsTumbled);
constexpr SupervisorConditionBits kEStop = cb(supervisorConditionEmergencyStop);
constexpr SupervisorConditionBits kRpm = cb(supervisorConditionRPMatArmingValid);

// The ticks at which a level drone at rest runs the supervisor: every 40 ms from step 40.
void ticks(Crazyflie& cf, int n, const SensorInput& in = SensorInput{}) {
  for (int i = 0; i < n; ++i) cf.tick(in);
}

TEST(SupervisorStateMachine, StatesConditionsAndTheirNumbersAsTheReal) {
  EXPECT_EQ(supervisorStateNotInitialized, 0);
  EXPECT_EQ(supervisorStatePreFlChecksNotPassed, 1);
  EXPECT_EQ(supervisorStatePreFlChecksPassed, 2);
  EXPECT_EQ(supervisorStateArming, 3);
  EXPECT_EQ(supervisorStateReadyToFly, 4);
  EXPECT_EQ(supervisorStateFlying, 5);
  EXPECT_EQ(supervisorStateLanded, 6);
  EXPECT_EQ(supervisorStateReset, 7);
  EXPECT_EQ(supervisorStateWarningLevelOut, 8);
  EXPECT_EQ(supervisorStateExceptFreeFall, 9);
  EXPECT_EQ(supervisorStateLocked, 10);
  EXPECT_EQ(supervisorStateCrashed, 11);
  EXPECT_EQ(supervisorState_NrOfStates, 12);
  EXPECT_STREQ(supervisor_state_name(supervisorStateWarningLevelOut), "Warning, level out");
  EXPECT_EQ(supervisorCondition_NrOfConditions, 13);
  EXPECT_EQ(cb(supervisorConditionEmergencyStop), 0x20u);
  EXPECT_EQ(cb(supervisorConditionMotorsNotResponding), 0x1000u);
  EXPECT_STREQ(supervisor_condition_name(supervisorConditionCommanderWdtTimeout),
               "commanderWdtTimeout");
}

TEST(SupervisorStateMachine, TransitionsFirstMatchWins) {
  auto next = supervisor_state_update;
  EXPECT_EQ(next(supervisorStateNotInitialized, 0), supervisorStatePreFlChecksNotPassed);
  // Pre-flight checks pass unless tumbled (or a deck fault); an emergency stop goes first.
  EXPECT_EQ(next(supervisorStatePreFlChecksNotPassed, 0), supervisorStatePreFlChecksPassed);
  EXPECT_EQ(next(supervisorStatePreFlChecksNotPassed, kTumbled),
            supervisorStatePreFlChecksNotPassed);
  EXPECT_EQ(next(supervisorStatePreFlChecksNotPassed, kTumbled | kEStop),
            supervisorStateExceptFreeFall);
  EXPECT_EQ(next(supervisorStatePreFlChecksPassed, kArmed), supervisorStateArming);
  EXPECT_EQ(next(supervisorStatePreFlChecksPassed, 0), supervisorStatePreFlChecksPassed);
  // Arming: ready when the motors' check passes, back when disarmed or timed out.
  EXPECT_EQ(next(supervisorStateArming, kArmed | kRpm), supervisorStateReadyToFly);
  EXPECT_EQ(next(supervisorStateArming, kArmed), supervisorStateArming);
  EXPECT_EQ(next(supervisorStateArming, kRpm), supervisorStatePreFlChecksNotPassed);
  EXPECT_EQ(next(supervisorStateArming, kArmed | cb(supervisorConditionSpinupTimeout)),
            supervisorStatePreFlChecksNotPassed);
  EXPECT_EQ(next(supervisorStateReadyToFly, kArmed | kFlying), supervisorStateFlying);
  EXPECT_EQ(next(supervisorStateReadyToFly, kArmed | cb(supervisorConditionPreflightTimeout)),
            supervisorStatePreFlChecksNotPassed);
  // Flying: the watchdog's timeout before the tumble, the tumble before disarming.
  const SupervisorConditionBits fl = kArmed | kFlying;
  EXPECT_EQ(next(supervisorStateFlying, fl), supervisorStateFlying);
  EXPECT_EQ(next(supervisorStateFlying, fl | kTumbled), supervisorStateCrashed);
  EXPECT_EQ(next(supervisorStateFlying, kFlying), supervisorStateReset);
  EXPECT_EQ(next(supervisorStateFlying, fl | cb(supervisorConditionCommanderWdtWarning)),
            supervisorStateWarningLevelOut);
  EXPECT_EQ(next(supervisorStateFlying, fl | kTumbled | cb(supervisorConditionCommanderWdtTimeout)),
            supervisorStateExceptFreeFall);
  EXPECT_EQ(next(supervisorStateFlying, kArmed), supervisorStateLanded);
  EXPECT_EQ(next(supervisorStateLanded, kArmed), supervisorStateLanded);
  EXPECT_EQ(next(supervisorStateLanded, kArmed | cb(supervisorConditionLandingTimeout)),
            supervisorStateReset);
  EXPECT_EQ(next(supervisorStateLanded, fl), supervisorStateFlying);
  EXPECT_EQ(next(supervisorStateReset, fl), supervisorStatePreFlChecksNotPassed);
  // Level out: a tumble there is a free fall, not a crash; fresh setpoints fly on.
  EXPECT_EQ(next(supervisorStateWarningLevelOut, fl | kTumbled), supervisorStateExceptFreeFall);
  EXPECT_EQ(next(supervisorStateWarningLevelOut, fl), supervisorStateFlying);
  EXPECT_EQ(next(supervisorStateExceptFreeFall, 0), supervisorStateLocked);
  EXPECT_EQ(next(supervisorStateLocked, 0), supervisorStateLocked);
  // Crashed: out only when the flag is cleared and it is upright; an emergency stop locks.
  EXPECT_EQ(next(supervisorStateCrashed, cb(supervisorConditionIsCrashed)), supervisorStateCrashed);
  EXPECT_EQ(next(supervisorStateCrashed, kTumbled), supervisorStateCrashed);
  EXPECT_EQ(next(supervisorStateCrashed, 0), supervisorStatePreFlChecksNotPassed);
  EXPECT_EQ(next(supervisorStateCrashed, kEStop | kTumbled), supervisorStateLocked);
}

TEST(Supervisor, BootsThroughArmingToReadyOnItsOwn25HzTicks) {
  Crazyflie cf{testing::perfect_positioning()};
  const Supervisor& s = cf.stack().supervisor;
  ticks(cf, 39);
  EXPECT_EQ(s.state(), supervisorStateNotInitialized);
  ticks(cf, 1);  // step 40
  EXPECT_EQ(s.state(), supervisorStatePreFlChecksNotPassed);
  EXPECT_FALSE(s.is_armed());
  ticks(cf, 40);
  EXPECT_EQ(s.state(), supervisorStatePreFlChecksPassed);
  EXPECT_TRUE(s.is_armed());  // auto-arming on entering PreFlChecksPassed
  EXPECT_TRUE(s.can_be_armed());
  ticks(cf, 40);
  EXPECT_EQ(s.state(), supervisorStateArming);
  EXPECT_TRUE(s.motors_allowed());
  EXPECT_FALSE(s.can_fly());
  ticks(cf, 39);
  EXPECT_FALSE(s.can_fly());
  ticks(cf, 1);  // step 160
  EXPECT_EQ(s.state(), supervisorStateReadyToFly);
  EXPECT_TRUE(s.can_fly());
  const std::uint16_t bits = cf.stack().supervisor_bitfield();
  EXPECT_FALSE(bits & (1u << kBitCanBeArmed));  // only in PreFlChecksPassed
  EXPECT_TRUE(bits & (1u << kBitIsArmed));
  EXPECT_TRUE(bits & (1u << kBitIsAutoArmed));
  EXPECT_TRUE(bits & (1u << kBitCanFly));
  EXPECT_FALSE(bits & (1u << kBitIsFlying));
  // No plan was ever started: the high-level commander's trajectory counts as finished,
  // as the real crtpCommanderHighLevelIsTrajectoryFinished() says (info 0x020E here: armed,
  // auto-armed, can fly, trajectory finished).
  EXPECT_TRUE(bits & (1u << kBitHlTrajFinished));
  EXPECT_EQ(bits, 0x020E);
  EXPECT_EQ(*cf.log_value("supervisor.info"), bits);
}

TEST(SupervisorPort9, BitfieldInfoBitsArmAndRecover) {
  Crazyflie cf{testing::perfect_positioning()};
  ticks(cf, 200);
  const std::uint16_t bits = cf.stack().supervisor_bitfield();
  auto r = exchange(cf, Pack().u8(0x0C).to(CrtpPort::Supervisor, 0));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x8C, static_cast<std::uint8_t>(bits),
                                                      static_cast<std::uint8_t>(bits >> 8)}));
  r = exchange(cf, Pack().u8(0x04).to(CrtpPort::Supervisor, 0));  // can fly
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x84, 1}));
  r = exchange(cf, Pack().u8(0x01).u8(1).to(CrtpPort::Supervisor, 1));  // arm: already armed
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x81, 1, 1}));
  r = exchange(cf, Pack().u8(0x01).u8(0).to(CrtpPort::Supervisor, 1));  // disarm
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x81, 1, 0}));
  ticks(cf, 40);
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStatePreFlChecksNotPassed);
  EXPECT_FALSE(cf.stack().supervisor.can_fly());
  // Arming is refused outside PreFlChecksPassed.
  r = exchange(cf, Pack().u8(0x01).u8(1).to(CrtpPort::Supervisor, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x81, 0, 0}));
  ticks(cf, 40);  // PreFlChecksPassed: auto-armed again
  EXPECT_TRUE(cf.stack().supervisor.is_armed());
  ticks(cf, 80);
  EXPECT_TRUE(cf.stack().supervisor.can_fly());
  r = exchange(cf, Pack().u8(0x02).to(CrtpPort::Supervisor, 1));  // recover: not crashed
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x82, 1, 1}));
  EXPECT_TRUE(exchange(cf, Pack().u8(0x55).to(CrtpPort::Supervisor, 0)).empty());
}

TEST(Supervisor, PreflightTimeoutDisarmsAndAutoArmingReArms) {
  Crazyflie cf{testing::perfect_positioning()};
  ASSERT_TRUE(cf.set_param("supervisor.prefltTimeout", 1000));
  const Supervisor& s = cf.stack().supervisor;
  ticks(cf, 160);
  ASSERT_EQ(s.state(), supervisorStateReadyToFly);
  // Armed at step 160 (ms 159); the timeout is "more than 1000 ms": the run at ms 1199.
  ticks(cf, 1000);
  EXPECT_EQ(s.state(), supervisorStateReadyToFly);
  ticks(cf, 40);
  EXPECT_EQ(s.state(), supervisorStatePreFlChecksNotPassed);
  EXPECT_FALSE(s.is_armed());
  ticks(cf, 120);
  EXPECT_EQ(s.state(), supervisorStateReadyToFly);
  EXPECT_TRUE(s.is_armed());
}

TEST(Supervisor, LandedTimeoutResetsAndReArms) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  const Supervisor& s = cf.stack().supervisor;
  fly(cf, quad, 200);
  cf.receive(takeoff_or_land(7, 0.5f, 1.0f));
  fly(cf, quad, 1500);
  ASSERT_EQ(s.state(), supervisorStateFlying);
  EXPECT_TRUE(s.is_flying());
  EXPECT_EQ(*cf.log_value("sys.isFlying"), 1);
  cf.receive(takeoff_or_land(8, 0.0f, 1.0f));
  // Landing, then the high-level commander stops; motors idle for 2 s before "landed".
  bool landed = false, reset = false;
  for (int i = 0; i < 8000 && !reset; ++i) {
    fly(cf, quad, 1);
    landed = landed || s.state() == supervisorStateLanded;
    reset = landed && s.state() == supervisorStatePreFlChecksNotPassed;
  }
  EXPECT_TRUE(landed);
  EXPECT_TRUE(reset);
  EXPECT_FALSE(s.is_flying());
  fly(cf, quad, 200);
  EXPECT_EQ(s.state(), supervisorStateReadyToFly);
}

TEST(CommanderWatchdog, LevelOutAt500msShutdownAt2s) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  fly(cf, quad, 200);
  cf.receive(takeoff_or_land(7, 1.0f, 1.5f));
  fly(cf, quad, 3000);
  ASSERT_EQ(cf.stack().supervisor.state(), supervisorStateFlying);
  // One streamed setpoint (priority 2 stops the planner), then silence.
  cf.receive(Pack().u8(7).f(0).f(0).f(1.0f).f(0).to(CrtpPort::GenericSetpoint, 0));
  fly(cf, quad, 450);
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateFlying);
  fly(cf, quad, 100);
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateWarningLevelOut);
  EXPECT_TRUE(cf.stack().supervisor.is_flying());
  const setpoint_t& sp = cf.stack().setpoint;
  EXPECT_EQ(sp.mode.x, modeDisable);
  EXPECT_EQ(sp.mode.roll, modeAbs);
  EXPECT_EQ(sp.attitude.roll, 0);
  EXPECT_EQ(sp.mode.yaw, modeVelocity);
  EXPECT_EQ(sp.mode.z, modeAbs);  // z kept
  EXPECT_NEAR(quad.p[2], 1.0, 0.1);
  fly(cf, quad, 1390);  // t = 1.94 s after the last setpoint
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateWarningLevelOut);
  EXPECT_GT(cf.motor_pwm()[0], 0);
  fly(cf, quad, 150);
  for (auto m : cf.motor_pwm()) EXPECT_EQ(m, 0);
  EXPECT_TRUE(cf.stack().supervisor.is_locked());
  // Locked stays locked: the high-level commander is blocked.
  auto r = exchange(cf, takeoff_or_land(7, 1.0f, 1.0f));
  EXPECT_EQ(r[0].data[3], kEBUSY);
  fly(cf, quad, 5000);
  EXPECT_TRUE(cf.stack().supervisor.is_locked());
}

TEST(Supervisor, TumbleWhileFlyingCrashesAndNeedsRecovery) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  fly(cf, quad, 200);
  cf.receive(takeoff_or_land(7, 0.5f, 1.0f));
  fly(cf, quad, 2000);
  ASSERT_EQ(cf.stack().supervisor.state(), supervisorStateFlying);
  SensorInput flipped = quad.sensors();
  flipped.acc_g[2] = -1.0f;  // upside down
  for (int i = 0; i < 200; ++i) {
    cf.set_true_pose(quad.pose());
    cf.tick(flipped);
  }
  EXPECT_TRUE(cf.stack().supervisor.is_tumbled());
  EXPECT_TRUE(cf.stack().supervisor.is_crashed());
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateCrashed);
  EXPECT_FALSE(cf.stack().supervisor.is_armed());
  for (auto m : cf.motor_pwm()) EXPECT_EQ(m, 0);
  EXPECT_FALSE(cf.stack().supervisor.request_crash_recovery());  // still upside down
  SensorInput level;
  ticks(cf, 2000, level);  // lying still past the supervisor's 2 s thrust hysteresis
  EXPECT_TRUE(cf.stack().supervisor.is_crashed());  // no recovery without a request
  auto r = exchange(cf, Pack().u8(0x02).to(CrtpPort::Supervisor, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x82, 1, 1}));
  EXPECT_FALSE(cf.stack().supervisor.is_crashed());  // the flag clears at once
  ticks(cf, 200, level);  // through PreFlChecksNotPassed, PreFlChecksPassed and Arming
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateReadyToFly);
  EXPECT_TRUE(cf.stack().supervisor.can_fly());
}

TEST(Supervisor, SlowTumbleNeedsOneSecondAndFreeFallIsNoTumble) {
  Crazyflie cf{testing::perfect_positioning()};
  SensorInput tilted;
  tilted.acc_g[2] = 0.3f;  // on its side
  ticks(cf, 900, tilted);
  EXPECT_FALSE(cf.stack().supervisor.is_tumbled());
  ticks(cf, 200, tilted);
  EXPECT_TRUE(cf.stack().supervisor.is_tumbled());
  EXPECT_EQ(*cf.log_value("sys.isTumbled"), 1);
  EXPECT_FALSE(cf.stack().supervisor.can_fly());  // tumbled on the ground: not ready
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStatePreFlChecksNotPassed);
  // Free fall (every axis below 0.1 g) restarts the clock: never a tumble.
  Crazyflie cf2{testing::perfect_positioning()};
  SensorInput falling;
  falling.acc_g[2] = 0.0f;
  ticks(cf2, 3000, falling);
  EXPECT_FALSE(cf2.stack().supervisor.is_tumbled());
}

TEST(Supervisor, TumbleCheckSwitch) {
  Crazyflie cf{testing::perfect_positioning()};
  ASSERT_TRUE(cf.set_param("supervisor.tmblChckEn", 0));
  SensorInput upside_down;
  upside_down.acc_g[2] = -1.0f;
  ticks(cf, 1000, upside_down);
  EXPECT_FALSE(cf.stack().supervisor.is_tumbled());
  EXPECT_TRUE(cf.stack().supervisor.can_fly());
  ASSERT_TRUE(cf.set_param("supervisor.tmblChckEn", 1));
  ticks(cf, 200, upside_down);
  EXPECT_TRUE(cf.stack().supervisor.is_tumbled());
  EXPECT_FALSE(cf.stack().supervisor.can_fly());
}

TEST(Supervisor, CrashDetectionByAcceleration) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  ASSERT_TRUE(cf.set_param("supervisor.crashDetectGs", 2.0));
  fly(cf, quad, 200);
  cf.receive(takeoff_or_land(7, 0.5f, 1.0f));
  fly(cf, quad, 2000);
  ASSERT_EQ(cf.stack().supervisor.state(), supervisorStateFlying);
  EXPECT_NEAR(*cf.log_value("supervisor.accNorm"), 1.0, 0.1);
  // A 2.5 g knock is within | |acc| - 1 | <= 2; a 3.5 g one is a crash at once.
  SensorInput knock = quad.sensors();
  knock.acc_g[0] = 2.3f;
  for (int i = 0; i < 40; ++i) cf.tick(knock);
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateFlying);
  knock.acc_g[0] = 3.4f;
  for (int i = 0; i < 40; ++i) cf.tick(knock);
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateCrashed);
  EXPECT_GT(*cf.log_value("supervisor.accNorm"), 3.0);
}

TEST(Supervisor, EmergencyStopLocksUntilReboot) {
  Crazyflie cf{testing::perfect_positioning()};
  const Supervisor& s = cf.stack().supervisor;
  ticks(cf, 200);
  ASSERT_EQ(s.state(), supervisorStateReadyToFly);
  cf.receive(Pack().u8(0x03).to(CrtpPort::Supervisor, 1));  // emergency stop
  ticks(cf, 40);
  EXPECT_EQ(s.state(), supervisorStateExceptFreeFall);
  EXPECT_FALSE(s.motors_allowed());
  ticks(cf, 40);
  EXPECT_TRUE(s.is_locked());
  EXPECT_TRUE(cf.stack().supervisor_bitfield() & (1u << kBitIsLocked));
  auto r = exchange(cf, Pack().u8(0x02).to(CrtpPort::Supervisor, 1));  // recovery: no way out
  ticks(cf, 1000);
  EXPECT_TRUE(s.is_locked());
  r = exchange(cf, Pack().u8(0x01).u8(1).to(CrtpPort::Supervisor, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x81, 0, 0}));
}

TEST(Supervisor, StabilizerStopParamLocks) {
  Crazyflie cf{testing::perfect_positioning()};
  ticks(cf, 200);
  ASSERT_TRUE(cf.set_param("stabilizer.stop", 1));
  ticks(cf, 80);
  EXPECT_TRUE(cf.stack().supervisor.is_locked());
  ASSERT_TRUE(cf.set_param("stabilizer.stop", 0));
  ticks(cf, 80);
  EXPECT_TRUE(cf.stack().supervisor.is_locked());
}

TEST(Supervisor, EmergencyStopWatchdogTripsAfter1s) {
  Crazyflie cf{testing::perfect_positioning()};
  cf.receive(Pack().u8(0x04).to(CrtpPort::Supervisor, 1));
  ticks(cf, 900);
  EXPECT_FALSE(cf.stack().supervisor.is_locked());
  ticks(cf, 200);
  EXPECT_TRUE(cf.stack().supervisor.is_locked());
}

}  // namespace
}  // namespace crazysim::fw
