#include "firmware/estimator/estimator_ukf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "firmware/stack.h"
#include "tests/firmware/toy_quad.h"

namespace crazysim::fw {
namespace {

using testing::ToyQuad;

TEST(Ukf, ParamsAndLogsOfTheRealFirmwareWithItsDefaults) {
  Crazyflie cf{PlatformConfig{}};
  struct G {
    const char* name;
    double v;
  };
  for (const G& g :
       {G{"ukf.resetEstimation", 1}, G{"ukf.useNavFilter", 1}, G{"ukf.sigmaInitPos_xy", 50},
        G{"ukf.sigmaInitPos_z", 1}, G{"ukf.sigmaInitVel", 0.0001}, G{"ukf.sigmaInitAtt", 0.01},
        G{"ukf.procNoiseA_h", 4.4755e-6}, G{"ukf.procNoiseA_z", 3.4137e-5},
        G{"ukf.procNoiseVel_h", 0}, G{"ukf.procNoiseVel_z", 0}, G{"ukf.procNoiseRate_h", 9.2495e-7},
        G{"ukf.procNoiseRate_z", 2.3124e-7}, G{"ukf.baroNoise", 6.25}, G{"ukf.qualityGateTof", 100},
        G{"ukf.qualityGateFlow", 1000.63}, G{"ukf.qualityGateTdoa", 1000.63},
        G{"ukf.qualityGateBaro", 3.64}, G{"ukf.qualityGateSweep", 1000.63}, G{"ukf.ukfw0", 0.6}}) {
    ASSERT_TRUE(cf.param(g.name).has_value()) << g.name;
    EXPECT_NEAR(*cf.param(g.name), g.v, 1e-4 * std::fabs(g.v) + 1e-12) << g.name;
  }
  const Registry& r = cf.registry();
  int nav = 0, sensor = 0, rates = 0;
  for (const LogEntry& e : r.logs()) {
    nav += e.group == "navFilter";
    sensor += e.group == "sensorFilter";
    rates += e.group == "ukf";
  }
  EXPECT_EQ(nav, 19);
  EXPECT_EQ(sensor, 11);
  EXPECT_EQ(rates, 6);
  EXPECT_EQ(r.logs()[static_cast<std::size_t>(r.find_log("navFilter.nanCounter"))].type,
            VarType::Uint32);
  EXPECT_EQ(r.logs()[static_cast<std::size_t>(r.find_log("navFilter.recAnchorId"))].type,
            VarType::Uint8);
}

TEST(Ukf, SelectedByParamAndBoot) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 3));
  cf.tick(in);
  EXPECT_STREQ(cf.stack().estimator().name(), "Error State UKF");
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 7));  // unknown: nothing changes
  cf.tick(in);
  EXPECT_STREQ(cf.stack().estimator().name(), "Error State UKF");
  PlatformConfig c;
  c.estimator = BootEstimator::Ukf;
  Crazyflie booted{c};
  EXPECT_EQ(*booted.param("stabilizer.estimator"), 3);
  EXPECT_STREQ(booted.stack().estimator().name(), "Error State UKF");
}

// The toy quad with a flow deck whose ToF and flow samples follow the deck's convention
// (tests/firmware/toy_quad.h has none): ToF 40 Hz, flow 100 Hz, barometer 50 Hz.
SensorInput flow_deck_sample(const ToyQuad& q, std::uint32_t tick) {
  SensorInput s = q.sensors();
  s.baro_fresh = tick % 20 == 0;
  double R[3][3];
  q.rot(R);
  const double h = std::max(0.1, q.p[2]);
  if (tick % 25 == 0) {
    s.tof_fresh = true;
    s.tof_m = static_cast<float>(std::max(0.0, q.p[2]) / R[2][2]);
  }
  if (tick % 10 == 0) {
    const double dt = 0.01, k = 10.0 * dt * 35.0 / 0.71674;
    double vb[2];
    for (int a = 0; a < 2; ++a) vb[a] = R[0][a] * q.v[0] + R[1][a] * q.v[1] + R[2][a] * q.v[2];
    s.flow_fresh = true;
    s.flow_dt_s = static_cast<float>(dt);
    s.flow_dpixel_x = static_cast<float>(k * (vb[0] * R[2][2] / h - q.w[1]));
    s.flow_dpixel_y = static_cast<float>(k * (vb[1] * R[2][2] / h + q.w[0]));
  }
  return s;
}

void fly_flow(Crazyflie& cf, ToyQuad& q, int ms) {
  for (int i = 0; i < ms; ++i) {
    cf.tick(flow_deck_sample(q, cf.tick_count()));
    q.step(cf.motor_pwm(), 0.001);
  }
}

// Standing still, the filter waits for the gyro calibration (1024 samples), averages its
// biases over the next second, then holds a level attitude and a zero position and velocity.
TEST(Ukf, AtRestBiasesThenAStillEstimate) {
  PlatformConfig c;
  c.estimator = BootEstimator::Ukf;
  c.flow_deck = true;
  Crazyflie cf{c};
  ToyQuad q;
  fly_flow(cf, q, 1900);
  EXPECT_FALSE(cf.stack().estimator_ukf.initializedNav);
  fly_flow(cf, q, 300);
  EXPECT_TRUE(cf.stack().estimator_ukf.initializedNav);
  EXPECT_EQ(*cf.param("ukf.resetEstimation"), 0);  // the boot reset ran and cleared it
  fly_flow(cf, q, 3000);
  EXPECT_NEAR(*cf.log_value("stateEstimate.x"), 0, 0.01);
  EXPECT_NEAR(*cf.log_value("stateEstimate.z"), 0, 0.02);
  EXPECT_NEAR(*cf.log_value("stateEstimate.roll"), 0, 0.1);
  EXPECT_NEAR(*cf.log_value("stateEstimate.qw"), 1, 1e-4);
  EXPECT_NEAR(*cf.log_value("ukf.rtPred"), 100, 1);  // predictions per second
  EXPECT_EQ(*cf.log_value("navFilter.nanCounter"), 0);
}

// Closed loop on the flow deck: takeoff, hold, a go_to, land. The UKF's flow model
// (30 pixels over 4.2 deg, no count scale) reads the deck's counts 19 % larger than the
// Kalman filter's model (35 pixels over 41 deg, 10 counts a pixel) that the simulated deck
// follows, so its velocity estimate is 1.19 times the truth and a go_to comes up short by
// about that factor: measured 0.41 m of 0.5 m here, believing 0.49 m. Height is the ToF's,
// unaffected.
TEST(Ukf, FlowDeckTakeoffHoldGoToLand) {
  PlatformConfig c;
  c.estimator = BootEstimator::Ukf;
  c.flow_deck = true;
  Crazyflie cf{c};
  ToyQuad q;
  fly_flow(cf, q, 2500);
  cf.receive(testing::takeoff_or_land(7, 1.0f, 2.0f));
  fly_flow(cf, q, 5000);
  // Height from the ToF: the estimate follows the truth within 1 cm (the PID's takeoff
  // overshoot of 8 cm, then its slow settling, are the controller's).
  double lo = 1e9, hi = -1e9, xy = 0, z_err = 0;
  for (int i = 0; i < 2000; ++i) {
    fly_flow(cf, q, 1);
    lo = std::min(lo, q.p[2]);
    hi = std::max(hi, q.p[2]);
    xy = std::max(xy, std::hypot(q.p[0], q.p[1]));
    z_err = std::max(z_err, std::fabs(*cf.log_value("stateEstimate.z") - q.p[2]));
  }
  EXPECT_GT(lo, 0.95);
  EXPECT_LT(hi, 1.1);
  EXPECT_LT(z_err, 0.01);
  EXPECT_LT(xy, 0.01);
  cf.receive(testing::go_to(0.5f, 0.0f, 1.0f, 2.0f));
  fly_flow(cf, q, 4000);
  EXPECT_NEAR(*cf.log_value("stateEstimate.x"), 0.5, 0.03);  // where it believes it is
  EXPECT_NEAR(q.p[0], 0.5 / 1.19, 0.04);                     // where it is
  EXPECT_NEAR(q.p[2], 1.0, 0.05);
  cf.receive(testing::takeoff_or_land(8, 0.0f, 2.0f));
  fly_flow(cf, q, 3000);
  EXPECT_LT(q.p[2], 0.03);
}

// Motion capture does not reach it: the real UKF has no position or pose update, so an
// EXT_POSE that disagrees with the IMU changes nothing.
TEST(Ukf, MotionCaptureIsNotFused) {
  PlatformConfig c;
  c.estimator = BootEstimator::Ukf;
  Crazyflie cf{c};
  ToyQuad q;
  q.p[0] = 0.8;  // the mocap sees the drone 0.8 m ahead of where the UKF starts
  testing::fly(cf, q, 3000, 10);
  EXPECT_NEAR(*cf.log_value("stateEstimate.x"), 0.0, 0.01);
}

}  // namespace
}  // namespace crazysim::fw
