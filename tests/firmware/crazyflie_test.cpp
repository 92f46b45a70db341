// The facade flown closed-loop on a minimal rigid body (no Simbody: the real physics is
// runtime's). Checks the whole chain's signs: takeoff, go_to, land, motors off.
#include "firmware/crazyflie.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "tests/firmware/toy_quad.h"

namespace crazysim::fw {
namespace {

using testing::go_to;
using testing::hl;
using testing::takeoff_or_land;
using testing::ToyQuad;

TEST(ClosedLoopToy, TakeoffGoToLandAndMotorsOff) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  double max_z = 0, min_z_hold = 10, x_at_9 = 0;
  for (int ms = 0; ms < 13000; ++ms) {
    if (ms == 1000) cf.receive(takeoff_or_land(7, 1.0f, 2.0f));
    if (ms == 5000) cf.receive(go_to(0.5f, 0.0f, 1.0f, 2.0f));
    if (ms == 9000) cf.receive(takeoff_or_land(8, 0.0f, 2.0f));
    cf.set_true_pose(quad.pose());
    cf.tick(quad.sensors());
    quad.step(cf.motor_pwm(), 0.001);
    max_z = std::max(max_z, quad.p[2]);
    if (ms >= 4000 && ms < 9000) min_z_hold = std::min(min_z_hold, quad.p[2]);
    if (ms == 8999) x_at_9 = quad.p[0];
  }
  EXPECT_LT(max_z, 1.1);
  EXPECT_GT(min_z_hold, 0.95);
  EXPECT_NEAR(x_at_9, 0.5, 0.05);
  EXPECT_LT(quad.p[2], 0.02);
  for (auto m : cf.motor_pwm()) EXPECT_EQ(m, 0);  // landed: idle null setpoint
  // The takeoff reply came back: [7, 0, <height byte 0>, 0].
  ASSERT_FALSE(cf.outbox().empty());
  EXPECT_EQ(cf.outbox()[0].data[0], 7);
  EXPECT_EQ(cf.outbox()[0].data[3], 0);
}

TEST(ClosedLoopToy, YawGoToTurnsTheRightWay) {
  Crazyflie cf{testing::perfect_positioning()};
  ToyQuad quad;
  for (int ms = 0; ms < 6000; ++ms) {
    if (ms == 100) cf.receive(takeoff_or_land(7, 0.5f, 1.0f));
    if (ms == 2000) cf.receive(hl({0.0f, 0.0f, 0.5f, 1.0f, 2.0f}, {12, 0, 0, 0}));  // yaw 1 rad
    cf.set_true_pose(quad.pose());
    cf.tick(quad.sensors());
    quad.step(cf.motor_pwm(), 0.001);
  }
  EXPECT_NEAR(*cf.log_value("stateEstimate.yaw"), 1.0 * 180.0 / M_PI, 3.0);
  EXPECT_NEAR(quad.p[2], 0.5, 0.05);
}

}  // namespace
}  // namespace crazysim::fw
