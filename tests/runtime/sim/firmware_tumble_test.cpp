// A flip in the world: the supervisor sees the tumble on the raw accelerometer, stops the
// motors, and the drone needs crash recovery before it flies again.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "firmware/crtp/supervisor_service.h"
#include "tests/runtime/sim/closed_loop_rig.h"

namespace crazysim::rt {
namespace {

using closed_loop::Rig;
using closed_loop::takeoff;

// Generic setpoint "manual" (type 11): roll, pitch, yaw rate (deg, deg/s), thrust, rate flag.
fw::CrtpPacket manual(float roll, float pitch, float yawrate, std::uint16_t thrust, bool rate) {
  std::vector<std::uint8_t> b = {11};
  for (float f : {roll, pitch, yawrate}) {
    std::uint8_t t[4];
    std::memcpy(t, &f, 4);
    for (std::uint8_t byte : t) b.push_back(byte);  // (insert: GCC 12 -Wstringop-overflow)
  }
  b.push_back(static_cast<std::uint8_t>(thrust & 0xFF));
  b.push_back(static_cast<std::uint8_t>(thrust >> 8));
  b.push_back(rate ? 1 : 0);
  return fw::CrtpPacket::make(fw::CrtpPort::GenericSetpoint, 0, b.data(), b.size());
}

// notifySetpointsStop (port 7, channel 1, type 0, u32 ms the last setpoint stays valid).
fw::CrtpPacket setpoints_stop() {
  const std::uint8_t b[] = {0, 0, 0, 0, 0};
  return fw::CrtpPacket::make(fw::CrtpPort::GenericSetpoint, 1, b, sizeof b);
}

fw::CrtpPacket recover() {
  const std::uint8_t b[] = {fw::SupervisorService::kRecoverSystem};
  return fw::CrtpPacket::make(fw::CrtpPort::Supervisor, fw::SupervisorService::kCommand, b, 1);
}

// Hover at 0.3 m, roll over at 720 deg/s below hover thrust, cut the thrust once upside
// down: the drone lands on its back (below the world's 3 m/s crash speed, so the airframe
// survives). Upside down, the raw accelerometer reads about -1 g: the supervisor calls it a
// tumble after 100 ms and crashes the flight; nothing flies until a recovery request, which
// is refused while the drone lies on its back and accepted once it is set upright.
TEST(Tumble, FlipIsDetectedStopsMotorsAndNeedsRecovery) {
  Rig rig(fw::BootEstimator::Kalman, 1, true);
  rig.run_s(1.0);
  rig.cf->receive(takeoff(0.3f, 1.5f));
  rig.run_s(4.0);
  const auto& sup = rig.cf->stack().supervisor;
  ASSERT_EQ(sup.state(), fw::supervisorStateFlying);

  bool upside_down = false;
  for (int i = 0; i < 100 && !sup.is_crashed(); ++i) {
    const Eigen::Vector3d up = rig.truth().attitude * Eigen::Vector3d::UnitZ();
    upside_down = upside_down || up.z() < -0.9;
    rig.cf->receive(manual(upside_down ? 0.0f : 720.0f, 0, 0, upside_down ? 0 : 30000, true));
    rig.run_s(0.01);
  }
  ASSERT_TRUE(upside_down);
  ASSERT_TRUE(sup.is_crashed()) << "state " << sup.state();
  EXPECT_TRUE(sup.is_tumbled());
  EXPECT_FALSE(rig.truth().crashed) << "the airframe should survive this landing";
  EXPECT_LT((rig.truth().attitude * Eigen::Vector3d::UnitZ()).z(), -0.9);
  for (auto m : rig.cf->motor_pwm()) EXPECT_EQ(m, 0);

  // Crashed: a takeoff is not obeyed, and recovery is refused while it lies on its back.
  rig.cf->receive(takeoff(0.5f, 1.0f));
  rig.run_s(0.5);
  for (auto m : rig.cf->motor_pwm()) EXPECT_EQ(m, 0);
  rig.cf->receive(recover());
  rig.run_s(0.1);
  EXPECT_TRUE(sup.is_crashed());

  // Set upright by hand: the tumble clears, recovery is accepted, and it flies again.
  const Eigen::Vector3d p = rig.truth().position_m;
  rig.world->place(0, {p.x(), p.y(), 0.0}, Eigen::Quaterniond::Identity());
  // Wait out the supervisor's 2 s thrust hysteresis: a drone recovered sooner counts as
  // flying at once (as the real one), and with no fresh setpoint its commander watchdog
  // would take it from Flying through free fall to Locked.
  rig.run_s(2.0);
  EXPECT_FALSE(sup.is_tumbled());
  EXPECT_TRUE(sup.is_crashed());
  rig.cf->receive(recover());
  rig.run_s(1.0);
  EXPECT_FALSE(sup.is_crashed());
  // As with cflib: the stream ends with notifySetpointsStop, so the high-level commander's
  // priority is obeyed again.
  rig.cf->receive(setpoints_stop());
  rig.cf->receive(takeoff(0.5f, 1.5f));
  rig.run_s(3.0);
  EXPECT_NEAR(rig.truth().position_m.z(), 0.5, 0.1);
}

}  // namespace
}  // namespace crazysim::rt
