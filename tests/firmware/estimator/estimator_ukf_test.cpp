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
  // Units: the firmware's, on every physical quantity.
  auto param_unit = [&](const char* n) { return r.params()[r.find_param(n)].unit; };
  auto log_unit = [&](const char* n) { return r.logs()[r.find_log(n)].unit; };
  EXPECT_EQ(param_unit("ukf.sigmaInitPos_xy"), "m");
  EXPECT_EQ(param_unit("ukf.sigmaInitAtt"), "rad");
  EXPECT_EQ(param_unit("ukf.procNoiseA_h"), "m^2/s^3");
  EXPECT_EQ(param_unit("ukf.baroNoise"), "m^2");
  EXPECT_EQ(log_unit("navFilter.posZ"), "m");
  EXPECT_EQ(log_unit("navFilter.accX"), "m/s^2");
  EXPECT_EQ(log_unit("navFilter.omegaZ"), "rad/s");
  EXPECT_EQ(log_unit("navFilter.Psi"), "deg");
  EXPECT_EQ(log_unit("navFilter.procTimeFilter"), "s");
  EXPECT_EQ(log_unit("sensorFilter.dxPx"), "counts");
  EXPECT_EQ(log_unit("ukf.rtPred"), "1/s");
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
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 3);  // it reads back the one that runs
  PlatformConfig c;
  c.estimator = BootEstimator::Ukf;
  Crazyflie booted{c};
  EXPECT_EQ(*booted.param("stabilizer.estimator"), 3);
  EXPECT_STREQ(booted.stack().estimator().name(), "Error State UKF");
}

// The filter alone, fed by hand: a still IMU (1 g up, no rotation) at 1 kHz, the barometer
// at 50 Hz reading 100 m above sea level, and whatever a test queues.
struct Bench {
  EstimatorUkf ukf;
  Registry reg;
  MeasurementQueue queue;
  state_t state;
  sensorData_t imu;
  std::uint32_t tick = 1;  // the stabilizer's step; the filter's clock is tick - 1 ms
  float baro_asl_m = 100.0f;

  Bench() {
    ukf.register_params(reg);
    imu.acc = {0, 0, 1};
    ukf.init();
  }
  // A read by name, as a client's: the rate logs take their rate first.
  double log(const char* name) {
    ukf.update_rates(tick - 1);
    return reg.log_value(reg.find_log(name));
  }
  void run(int ms) {
    for (int i = 0; i < ms; ++i) {
      if ((tick - 1) % 20 == 0) {
        Measurement b;
        b.type = MeasurementType::Barometer;
        b.distance = baro_asl_m;
        queue.push(b);
      }
      ukf.update(&state, imu, queue, false, tick++);
    }
  }
  // The boot reset, then the bias average over 1000 still samples.
  void initialize() {
    for (int i = 0; i < 1100 && !ukf.initializedNav; ++i) run(1);
  }
  void push_tof(float m) {
    Measurement t;
    t.type = MeasurementType::Tof;
    t.distance = m;
    t.std_dev = 0.0025f;  // the zranger2 model below 2.5 m
    queue.push(t);
  }
  void push_flow(float dx, float dy) {
    Measurement f;
    f.type = MeasurementType::Flow;
    f.dpixel_x = dx;
    f.dpixel_y = dy;
    f.dt = 0.01f;
    f.std_dev_flow = 2.0f;
    queue.push(f);
  }
  // A ToF sample at `m` every 25 ms (40 Hz) for `ms`.
  void hold_tof(float m, int ms) {
    for (int i = 0; i < ms; i += 25) {
      push_tof(m);
      run(25);
    }
  }
};

TEST(UkfFilter, AveragesItsBiasesOverTheFirstThousandSamplesThenRests) {
  Bench b;
  b.imu.gyro = {0.5f, -0.3f, 0.2f};  // deg/s left over after the sensor calibration
  b.imu.acc = {0.01f, 0, 1.02f};     // g
  b.run(1000);
  EXPECT_FALSE(b.ukf.initializedNav);
  EXPECT_EQ(b.log("ukf.rtPred"), 0.0);  // no second has passed yet
  b.run(2);
  EXPECT_TRUE(b.ukf.initializedNav);
  EXPECT_EQ(b.ukf.resetNavigation, 0);  // the boot reset ran and cleared the param
  b.run(3000);
  // The offsets were biases: 3 s later the estimate is still at rest, level, at 0.
  EXPECT_NEAR(b.state.position.x, 0, 1e-3);
  EXPECT_NEAR(b.state.position.z, 0, 0.02);  // the barometer's zero is its own average
  EXPECT_NEAR(b.state.attitude.roll, 0, 0.01);
  EXPECT_NEAR(b.state.attitude.yaw, 0, 0.01);
  EXPECT_NEAR(b.log("navFilter.omegaX"), 0, 1e-4);
  EXPECT_NEAR(b.log("navFilter.accZ"), kGravity, 1e-3);  // m/s^2, gravity included
  // statsCnt: the predictions of the last second, at 100 Hz.
  EXPECT_NEAR(b.log("ukf.rtPred"), 100, 1);
  EXPECT_EQ(b.log("ukf.rtUpdate"), 0);  // the real module never reports an update
  EXPECT_FLOAT_EQ(b.log("navFilter.procTimeFilter"), 0.001f);  // s, one pass a tick
  EXPECT_EQ(b.log("navFilter.nanCounter"), 0);
}

TEST(UkfFilter, PredictionIntegratesAccelerationAndRateAndGrowsTheCovariance) {
  Bench b;
  b.initialize();
  const float p_vel0 = b.ukf.covNavFilter[3][3];
  b.imu.acc = {0.1f, 0, 1};    // 0.981 m/s^2 forward
  b.imu.gyro = {0, 0, 10.0f};  // 10 deg/s yaw
  b.run(1000);
  // Forward in the turning body frame: about 0.98 m/s along a 10 deg arc.
  const double v = std::hypot(b.ukf.stateNav[3], b.ukf.stateNav[4]);
  EXPECT_NEAR(v, 0.981, 0.02);
  EXPECT_NEAR(std::hypot(b.ukf.stateNav[0], b.ukf.stateNav[1]), 0.49, 0.02);
  EXPECT_NEAR(b.state.attitude.yaw, 10.0, 0.15);        // deg
  EXPECT_GT(b.ukf.covNavFilter[3][3], p_vel0 + 4e-6f);  // procNoiseA_h over 1 s
  EXPECT_GT(b.ukf.covNavFilter[8][8], b.ukf.stdDevInitialAtt * b.ukf.stdDevInitialAtt);
}

TEST(UkfFilter, TofPullsTheHeightAndItsGateRejectsAnOutlierAndTheNextFlow) {
  Bench b;
  b.initialize();
  b.hold_tof(0.5f, 500);
  EXPECT_NEAR(b.ukf.stateNav[2], 0.5, 0.005);
  EXPECT_LT(b.ukf.covNavFilter[2][2], 1e-4f);               // from 1 m^2
  EXPECT_FLOAT_EQ(b.log("sensorFilter.distPred"), 0.5f);    // the measured range (real name)
  EXPECT_NEAR(b.log("sensorFilter.distMeas"), 0.5, 0.005);  // the predicted one
  EXPECT_LT(b.log("sensorFilter.innoChTof"), b.ukf.qualGateTof);
  // A 2 m reading is an outlier: not fused, and the flow after it is kept out.
  b.push_tof(2.0f);
  b.push_flow(40, 0);
  b.run(1);
  EXPECT_GT(b.log("sensorFilter.innoChTof"), b.ukf.qualGateTof);
  EXPECT_NEAR(b.ukf.stateNav[2], 0.5, 0.005);
  EXPECT_NEAR(b.ukf.stateNav[3], 0, 1e-3);
  // A good ToF lets the flow in again: 40 counts forward at 0.5 m is forward motion.
  b.push_tof(0.5f);
  b.push_flow(40, 0);
  b.run(1);
  EXPECT_GT(b.ukf.stateNav[3], 0.05);  // m/s
  EXPECT_NEAR(b.ukf.stateNav[4], 0, 0.01);
  EXPECT_FLOAT_EQ(b.log("sensorFilter.dxPx"), 40.0f);
}

TEST(UkfFilter, FlowMovesTheVelocityOnEachAxisWithItsSign) {
  for (int axis = 0; axis < 2; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      Bench b;
      b.initialize();
      b.hold_tof(0.8f, 300);
      for (int i = 0; i < 20; ++i) {  // 0.2 s of 100 Hz flow
        b.push_flow(axis == 0 ? 10 * sign : 0, axis == 1 ? 10 * sign : 0);
        if (i % 3 == 0) b.push_tof(0.8f);
        b.run(10);
      }
      // 10 counts in 10 ms at 0.8 m is about 0.47 m/s by the UKF's model (30 px / 4.2 deg).
      const float v_along = b.ukf.stateNav[3 + axis], v_across = b.ukf.stateNav[4 - axis];
      EXPECT_GT(sign * v_along, 0.2f) << axis << " " << sign;
      EXPECT_LT(sign * v_along, 0.6f) << axis << " " << sign;
      EXPECT_NEAR(v_across, 0, 0.02) << axis << " " << sign;
    }
  }
}

TEST(UkfFilter, BarometerFusesAroundItsZeroAndItsGateRejectsAJump) {
  Bench b;
  b.initialize();  // the zero: 100 m
  b.baro_asl_m = 101.0f;
  b.run(40);  // two samples 1 m up: well inside the gate (1 m^2 / (1 + 6.25 m^2))
  EXPECT_GT(b.ukf.stateNav[2], 0.15);
  EXPECT_LT(b.ukf.stateNav[2], 0.6);
  const float z = b.ukf.stateNav[2];
  b.baro_asl_m = 110.0f;  // a 10 m jump: (10 m)^2 / Pyy is far above 3.64
  b.run(40);
  EXPECT_NEAR(b.ukf.stateNav[2], z, 0.01);
}

TEST(UkfFilter, ResetEstimationStartsOverWithANewBiasAverage) {
  Bench b;
  b.initialize();
  b.hold_tof(0.5f, 200);
  ASSERT_NEAR(b.ukf.stateNav[2], 0.5, 0.01);
  const int i = b.reg.find_param("ukf.resetEstimation");
  ASSERT_TRUE(b.reg.set_param_value(i, 1));
  b.run(1);
  EXPECT_EQ(b.reg.param_value(i), 0);  // it clears itself
  EXPECT_FALSE(b.ukf.initializedNav);
  EXPECT_EQ(b.ukf.stateNav[2], 0.0f);
  EXPECT_EQ(b.ukf.covNavFilter[2][2], 1.0f);  // sigmaInitPos_z^2
  b.hold_tof(0.5f, 500);                      // ignored while it averages
  EXPECT_EQ(b.ukf.stateNav[2], 0.0f);
  b.hold_tof(0.5f, 600);
  EXPECT_TRUE(b.ukf.initializedNav);
  EXPECT_NEAR(b.ukf.stateNav[2], 0.5, 0.01);
}

TEST(UkfFilter, ANaNMeasurementIsCountedAndDropped) {
  Bench b;
  b.initialize();
  b.hold_tof(0.5f, 200);
  float before[EstimatorUkf::kNav];
  for (int k = 0; k < EstimatorUkf::kNav; ++k) before[k] = b.ukf.stateNav[k];
  b.push_flow(std::nanf(""), 0);
  b.run(1);
  EXPECT_EQ(b.log("navFilter.nanCounter"), 1);
  for (int k = 0; k < EstimatorUkf::kNav; ++k) {
    EXPECT_TRUE(std::isfinite(b.ukf.stateNav[k])) << k;
    EXPECT_NEAR(b.ukf.stateNav[k], before[k], 1e-3) << k;
  }
  for (const auto& row : b.ukf.covNavFilter)
    for (float c : row) EXPECT_TRUE(std::isfinite(c));
  b.hold_tof(0.51f, 200);  // and it keeps working (a 1 cm step is inside the ToF gate)
  EXPECT_GT(b.ukf.stateNav[2], 0.503);
  EXPECT_EQ(b.log("navFilter.nanCounter"), 1);
}

// The one deviation in the filter's order: the real module keeps the sigma points of the
// covariance before the bias average (grown by a second of predictions) until its next
// prediction, and a measurement in that gap turns the covariance NaN for good.
TEST(UkfFilter, SigmaPointsFollowTheCovarianceRestartedAfterTheBiasAverage) {
  for (bool recompute : {false, true}) {
    Bench b;
    b.ukf.recomputeSigmaAtInit = recompute;
    b.initialize();  // the tick where the average ended; the next prediction is up to 9 ms on
    b.push_tof(0.3f);
    b.push_flow(1, 0);
    b.run(1);
    b.hold_tof(0.3f, 500);
    b.push_tof(0.3f);
    b.push_flow(40, 0);  // forward motion at 0.3 m
    b.run(1);
    bool finite = true;
    for (const auto& row : b.ukf.covNavFilter)
      for (float c : row) finite = finite && std::isfinite(c);
    EXPECT_EQ(finite, recompute);
    if (recompute) {
      EXPECT_NEAR(b.ukf.stateNav[2], 0.3, 0.01);
      EXPECT_GT(b.ukf.stateNav[3], 0.05);
      EXPECT_EQ(b.log("navFilter.nanCounter"), 0);
    } else {
      // Every update is dropped as NaN (or gated out by a NaN gate value): the flow no
      // longer reaches the velocity.
      EXPECT_GT(b.log("navFilter.nanCounter"), 0);
      EXPECT_NEAR(b.ukf.stateNav[3], 0, 1e-3);
    }
  }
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
  EXPECT_EQ(*cf.log_value("navFilter.nanCounter"), 0);
  // statsCnt's rule: a read takes the rate over the time since the last rate.
  cf.log_value("ukf.rtPred");
  fly_flow(cf, q, 1100);
  EXPECT_NEAR(*cf.log_value("ukf.rtPred"), 100, 1);  // predictions per second
  // Switched away, the UKF stops: its rate falls to 0 when read, its estimate stays.
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 2));
  const float z = cf.stack().estimator_ukf.stateNav[2];
  fly_flow(cf, q, 1100);
  EXPECT_EQ(*cf.log_value("ukf.rtPred"), 0);
  EXPECT_EQ(cf.stack().estimator_ukf.stateNav[2], z);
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
