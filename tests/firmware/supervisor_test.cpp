#include "firmware/supervisor.h"

#include <gtest/gtest.h>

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

TEST(Supervisor, BootsArmedAndReadyOnItsOwn25HzTicks) {
  Crazyflie cf{testing::perfect_positioning()};
  SensorInput in;
  for (int i = 0; i < 39; ++i) cf.tick(in);
  EXPECT_FALSE(cf.stack().supervisor.can_fly());
  for (int i = 0; i < 100; ++i) cf.tick(in);
  const Supervisor& s = cf.stack().supervisor;
  EXPECT_EQ(s.state(), supervisorStateReadyToFly);
  EXPECT_TRUE(s.can_fly());
  const std::uint16_t bits = cf.stack().supervisor_bitfield();
  EXPECT_TRUE(bits & (1u << kBitCanBeArmed));
  EXPECT_TRUE(bits & (1u << kBitIsArmed));
  EXPECT_TRUE(bits & (1u << kBitIsAutoArmed));
  EXPECT_TRUE(bits & (1u << kBitCanFly));
  EXPECT_FALSE(bits & (1u << kBitIsFlying));
  EXPECT_EQ(*cf.log_value("supervisor.info"), bits);
}

TEST(SupervisorPort9, BitfieldInfoBitsArmAndRecover) {
  Crazyflie cf{testing::perfect_positioning()};
  SensorInput in;
  for (int i = 0; i < 100; ++i) cf.tick(in);
  const std::uint16_t bits = cf.stack().supervisor_bitfield();
  auto r = exchange(cf, Pack().u8(0x0C).to(CrtpPort::Supervisor, 0));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x8C, static_cast<std::uint8_t>(bits),
                                                      static_cast<std::uint8_t>(bits >> 8)}));
  r = exchange(cf, Pack().u8(0x04).to(CrtpPort::Supervisor, 0));  // can fly
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x84, 1}));
  r = exchange(cf, Pack().u8(0x01).u8(0).to(CrtpPort::Supervisor, 1));  // disarm
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x81, 1, 0}));
  for (int i = 0; i < 50; ++i) cf.tick(in);
  EXPECT_FALSE(cf.stack().supervisor.can_fly());
  r = exchange(cf, Pack().u8(0x01).u8(1).to(CrtpPort::Supervisor, 1));  // arm
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x81, 1, 1}));
  for (int i = 0; i < 50; ++i) cf.tick(in);
  EXPECT_TRUE(cf.stack().supervisor.can_fly());
  r = exchange(cf, Pack().u8(0x02).to(CrtpPort::Supervisor, 1));  // recover: not crashed
  EXPECT_EQ(r[0].data[0], 0x82);
  EXPECT_EQ(r[0].data[2], 1);
  EXPECT_TRUE(exchange(cf, Pack().u8(0x55).to(CrtpPort::Supervisor, 0)).empty());
}

TEST(CommanderWatchdog, LevelOutAt500msShutdownAt2s) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  fly(cf, quad, 100);
  cf.receive(takeoff_or_land(7, 1.0f, 1.5f));
  fly(cf, quad, 3000);
  ASSERT_EQ(cf.stack().supervisor.state(), supervisorStateFlying);
  // One streamed setpoint (priority 2 stops the planner), then silence.
  cf.receive(Pack().u8(7).f(0).f(0).f(1.0f).f(0).to(CrtpPort::GenericSetpoint, 0));
  fly(cf, quad, 450);
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateFlying);
  fly(cf, quad, 100);
  EXPECT_EQ(cf.stack().supervisor.state(), supervisorStateWarningLevelOut);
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
}

TEST(Supervisor, TumbleWhileFlyingCrashesAndNeedsRecovery) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  fly(cf, quad, 100);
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
  for (auto m : cf.motor_pwm()) EXPECT_EQ(m, 0);
  EXPECT_FALSE(cf.stack().supervisor.request_crash_recovery());  // still upside down
  SensorInput level;
  for (int i = 0; i < 100; ++i) cf.tick(level);
  EXPECT_TRUE(cf.stack().supervisor.is_crashed());  // no recovery without a request
  auto r = exchange(cf, Pack().u8(0x02).to(CrtpPort::Supervisor, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0x82, 1, 1}));
  for (int i = 0; i < 200; ++i) cf.tick(level);
  EXPECT_FALSE(cf.stack().supervisor.is_crashed());
  EXPECT_TRUE(cf.stack().supervisor.can_fly());
}

TEST(Supervisor, SlowTumbleNeedsOneSecond) {
  Crazyflie cf{testing::perfect_positioning()};
  SensorInput tilted;
  tilted.acc_g[2] = 0.3f;  // on its side
  for (int i = 0; i < 900; ++i) cf.tick(tilted);
  EXPECT_FALSE(cf.stack().supervisor.is_tumbled());
  for (int i = 0; i < 200; ++i) cf.tick(tilted);
  EXPECT_TRUE(cf.stack().supervisor.is_tumbled());
  EXPECT_FALSE(cf.stack().supervisor.can_fly());  // tumbled on the ground: cannot arm
}

TEST(Supervisor, EmergencyStopWatchdogTripsAfter1s) {
  Crazyflie cf{testing::perfect_positioning()};
  SensorInput in;
  cf.receive(Pack().u8(0x04).to(CrtpPort::Supervisor, 1));
  for (int i = 0; i < 900; ++i) cf.tick(in);
  EXPECT_FALSE(cf.stack().supervisor.is_locked());
  for (int i = 0; i < 200; ++i) cf.tick(in);
  EXPECT_TRUE(cf.stack().supervisor.is_locked());
}

}  // namespace
}  // namespace crazysim::fw
