// Closed loop on the toy rigid body with the real estimators (the Simbody closed-loop
// tests are runtime's).
#include "firmware/estimator/estimator_kalman.h"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"
#include "tests/firmware/toy_quad.h"

namespace crazysim::fw {
namespace {

using testing::fly;
using testing::go_to;
using testing::takeoff_or_land;
using testing::ToyQuad;

struct Track {
  double min_z = 1e9, max_z = -1e9;
};

TEST(KalmanClosedLoop, MocapHoverHoldsAndGoToSettles) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  Crazyflie cf{config};
  ASSERT_STREQ(cf.stack().estimator().name(), "Kalman");
  ToyQuad quad;
  quad.p[0] = 0.3;  // away from the origin: the first pose snaps the position
  fly(cf, quad, 1000, 10);
  EXPECT_NEAR(*cf.log_value("stateEstimate.x"), 0.3, 0.01);
  cf.receive(takeoff_or_land(7, 1.0f, 2.0f));
  // The PID's z integrator winds up while thrustBase (36000) is below this mass's hover
  // thrust (about 38800), so the takeoff overshoots ~8 cm and settles over seconds.
  fly(cf, quad, 9000, 10);
  Track t;
  for (int i = 0; i < 2000; ++i) {
    fly(cf, quad, 1, 10);
    t.min_z = std::min(t.min_z, quad.p[2]);
    t.max_z = std::max(t.max_z, quad.p[2]);
  }
  EXPECT_GT(t.min_z, 0.97);
  EXPECT_LT(t.max_z, 1.03);
  cf.receive(go_to(0.8f, 0.0f, 1.0f, 2.0f));
  fly(cf, quad, 4000, 10);
  EXPECT_NEAR(quad.p[0], 0.8, 0.05);
  EXPECT_NEAR(quad.p[2], 1.0, 0.05);
  cf.receive(takeoff_or_land(8, 0.0f, 2.0f));
  fly(cf, quad, 3000, 10);
  EXPECT_LT(quad.p[2], 0.03);
  for (auto m : cf.motor_pwm()) EXPECT_EQ(m, 0);
}

TEST(ComplementaryClosedLoop, HoldsAltitudeHasNoHorizontalPosition) {
  PlatformConfig config;
  config.estimator = BootEstimator::Auto;  // no deck: complementary
  Crazyflie cf{config};
  ASSERT_STREQ(cf.stack().estimator().name(), "Complementary");
  ToyQuad quad;
  fly(cf, quad, 1000);
  cf.receive(takeoff_or_land(7, 0.5f, 2.0f));
  fly(cf, quad, 5000);
  EXPECT_NEAR(quad.p[2], 0.5, 0.05);
  EXPECT_EQ(*cf.log_value("stateEstimate.x"), 0.0);
  EXPECT_EQ(*cf.log_value("stateEstimate.y"), 0.0);
  // Positions sent to it are thrown away.
  cf.receive(testing::ext_pose(quad));
  fly(cf, quad, 100);
  EXPECT_EQ(*cf.log_value("stateEstimate.x"), 0.0);
}

TEST(KalmanTask, RateLogs) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  Crazyflie cf{config};
  SensorInput in;
  in.acc_g[2] = 1.0f;
  for (int i = 0; i < 2500; ++i) cf.tick(in);  // past the first window (from boot)
  // The task runs every tick, predicts at 100 Hz, and with no measurement finalizes only
  // after a prediction.
  EXPECT_NEAR(*cf.log_value("kalman.rtUpdate"), 1000.0, 1.0);
  EXPECT_NEAR(*cf.log_value("kalman.rtPred"), 100.0, 1.0);
  EXPECT_NEAR(*cf.log_value("kalman.rtFinal"), 100.0, 1.0);
  // Positions at 100 Hz on the ticks between predictions: a finalize after each as well.
  const CrtpPacket position = testing::Pack().f(0.0f).f(0.0f).f(0.0f).to(CrtpPort::Localization, 0);
  for (int i = 0; i < 2000; ++i) {
    if (cf.tick_count() % 10 == 5) cf.receive(position);
    cf.tick(in);
  }
  EXPECT_NEAR(*cf.log_value("kalman.rtPred"), 100.0, 1.0);
  EXPECT_NEAR(*cf.log_value("kalman.rtFinal"), 200.0, 1.0);
  // Another estimator: the filter no longer runs, its rates fall to 0 (a read takes the
  // rate since the last one, so the window after the switch).
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 1));
  for (int i = 0; i < 10; ++i) cf.tick(in);
  EXPECT_GT(*cf.log_value("kalman.rtUpdate"), 900.0);  // up to the switch
  for (int i = 0; i < 1100; ++i) cf.tick(in);
  EXPECT_EQ(*cf.log_value("kalman.rtUpdate"), 0.0);
  EXPECT_EQ(*cf.log_value("kalman.rtPred"), 0.0);
  EXPECT_EQ(*cf.log_value("kalman.rtFinal"), 0.0);
}

TEST(EstimatorSwitch, ParamWriteSwitchesEstimator) {
  Crazyflie cf{PlatformConfig{}};
  // No deck: the automatic choice at boot is complementary.
  EXPECT_STREQ(cf.stack().estimator().name(), "Complementary");
  SensorInput in;
  cf.tick(in);
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 2));
  cf.tick(in);
  EXPECT_STREQ(cf.stack().estimator().name(), "Kalman");
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 1));
  cf.tick(in);
  EXPECT_STREQ(cf.stack().estimator().name(), "Complementary");
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 9));  // not an estimator: ignored
  cf.tick(in);
  EXPECT_STREQ(cf.stack().estimator().name(), "Complementary");
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 1);  // and it reads back the one that runs
}

// 0 at run time is stateEstimatorSwitchTo's default, complementary, even on a flow-deck
// drone that booted on Kalman (the deck's requirement counts at boot only); the param then
// reads back 1.
TEST(EstimatorSwitch, ZeroAtRunTimeIsComplementaryAndReadsBackOne) {
  PlatformConfig config;
  config.flow_deck = true;
  Crazyflie cf{config};
  EXPECT_STREQ(cf.stack().estimator().name(), "Kalman");
  SensorInput in;
  cf.tick(in);
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 0));
  cf.tick(in);
  EXPECT_STREQ(cf.stack().estimator().name(), "Complementary");
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 1);
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 2));
  cf.tick(in);
  EXPECT_STREQ(cf.stack().estimator().name(), "Kalman");
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 2);
}

}  // namespace
}  // namespace crazysim::fw

namespace crazysim::fw {
namespace {

TEST(MellingerClosedLoop, KalmanMocapHoverAndGoTo) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  Crazyflie cf{config};
  ASSERT_TRUE(cf.set_param("stabilizer.controller", 2));
  testing::ToyQuad quad;
  testing::fly(cf, quad, 1000, 10);
  EXPECT_STREQ(cf.stack().controller().name(), "Mellinger");
  cf.receive(testing::takeoff_or_land(7, 1.0f, 2.0f));
  testing::fly(cf, quad, 6000, 10);
  double min_z = 1e9, max_z = -1e9;
  for (int i = 0; i < 2000; ++i) {
    testing::fly(cf, quad, 1, 10);
    min_z = std::min(min_z, quad.p[2]);
    max_z = std::max(max_z, quad.p[2]);
  }
  EXPECT_GT(min_z, 0.97);
  EXPECT_LT(max_z, 1.03);
  cf.receive(testing::go_to(0.5f, -0.3f, 1.0f, 2.0f));
  testing::fly(cf, quad, 4000, 10);
  EXPECT_NEAR(quad.p[0], 0.5, 0.05);
  EXPECT_NEAR(quad.p[1], -0.3, 0.05);
  EXPECT_NEAR(quad.p[2], 1.0, 0.05);
  cf.receive(testing::takeoff_or_land(8, 0.0f, 2.0f));
  testing::fly(cf, quad, 3000, 10);
  EXPECT_LT(quad.p[2], 0.03);
  for (auto m : cf.motor_pwm()) EXPECT_EQ(m, 0);
}

}  // namespace
}  // namespace crazysim::fw

namespace crazysim::fw {
namespace {

TEST(PerfectPositioning, TruePoseFeedsKalmanWhenAsked) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  config.perfect_pose_to_estimator = true;
  Crazyflie cf{config};
  testing::ToyQuad quad;
  quad.p[0] = -0.4;
  testing::fly(cf, quad, 500);  // no mocap packets: only set_true_pose
  EXPECT_NEAR(*cf.log_value("stateEstimate.x"), -0.4, 0.01);
  cf.receive(testing::takeoff_or_land(7, 0.8f, 2.0f));
  testing::fly(cf, quad, 6000);
  EXPECT_NEAR(quad.p[2], 0.8, 0.05);
  EXPECT_NEAR(quad.p[0], -0.4, 0.03);

  PlatformConfig plain;
  plain.estimator = BootEstimator::Kalman;  // without the flag the pose is not used
  Crazyflie cf2{plain};
  testing::ToyQuad quad2;
  quad2.p[0] = -0.4;
  testing::fly(cf2, quad2, 500);
  EXPECT_NEAR(*cf2.log_value("stateEstimate.x"), 0.0, 0.01);
}

// kalman.maxPos (kalman_supervisor.c): an estimate beyond it resets the filter, which then
// starts over from its initial position; 0 switches the check off.
TEST(KalmanSupervisor, EstimateBeyondMaxPosResetsTheFilter) {
  for (float max_pos : {0.5f, 0.0f}) {
    PlatformConfig config;
    config.estimator = BootEstimator::Kalman;
    config.perfect_pose_to_estimator = true;
    Crazyflie cf{config};
    ASSERT_TRUE(cf.set_param("kalman.maxPos", max_pos));
    EXPECT_FLOAT_EQ(*cf.param("kalman.maxVel"), 10.0f);
    testing::ToyQuad quad;
    quad.p[0] = 2.0;  // the pose says 2 m: beyond 0.5 m the estimate is thrown away
    testing::fly(cf, quad, 500);
    if (max_pos > 0)
      EXPECT_LT(std::fabs(*cf.log_value("stateEstimate.x")), 0.6) << max_pos;
    else
      EXPECT_NEAR(*cf.log_value("stateEstimate.x"), 2.0, 0.01) << max_pos;
  }
}

}  // namespace
}  // namespace crazysim::fw
