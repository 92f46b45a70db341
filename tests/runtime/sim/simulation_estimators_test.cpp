// Scenario drones on the real estimators, closed through the whole simulation: motion
// capture reaches Kalman only as localization packets over the simulated radio; a flow-deck
// drone has only its ToF and flow; a complementary drone has no horizontal position.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "runtime/report/json_report.h"
#include "runtime/sim/simulation.h"
#include "runtime/world/world.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

struct Band {
  double lo = 1e9, hi = -1e9;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// Steps `sim` until `t_s`, calling f() after every tick from `from_s` on.
template <class F>
void run_until(Simulation& sim, double t_s, double from_s, F f) {
  while (dsl::time_to_seconds(sim.now()) < t_s - 1e-9 && sim.step())
    if (dsl::time_to_seconds(sim.now()) >= from_s) f();
}
void run_until(Simulation& sim, double t_s) {
  run_until(sim, t_s, 1e9, [] {});
}

std::string mocap_flight(const std::string& controller) {
  return R"(
scenario "Kalman on motion capture over the radio"
duration 24 s
seed 21
radio { latency constant(2 ms) }
drone cf1 at (0, 0, 0) m { controller )" +
         controller + R"( }
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
at 14 s: cf1.go_to(position: (0.5, 0, 1) m, duration: 2 s)
at 21 s: cf1.land(duration: 2 s)
)";
}

class KalmanOverRadio : public ::testing::TestWithParam<const char*> {};

// After takeoff to 1 m the altitude holds within 3 cm; a 0.5 m go_to settles within 5 cm.
TEST_P(KalmanOverRadio, TakeoffHoldGoToLand) {
  dsl::Scenario s = testing::load(mocap_flight(GetParam()));
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.diagnostics().empty());
  fw::Crazyflie& cf = sim.firmware(0);
  ASSERT_STREQ(cf.stack().estimator().name(), "Kalman");
  const DroneTruth& truth = sim.world().truth(0);
  // The PID overshoots the takeoff and its z integrator settles over seconds (thrustBase is
  // below this airframe's hover thrust); the hold is judged after that, for 3 s.
  Band z, est_err;
  run_until(sim, 14.0, 11.0, [&] {
    z.add(truth.position_m.z());
    est_err.add(std::abs(*cf.log_value("stateEstimate.z") - truth.position_m.z()));
  });
  EXPECT_GT(z.lo, 0.97) << GetParam();
  EXPECT_LT(z.hi, 1.03) << GetParam();
  EXPECT_LT(est_err.hi, 0.01);  // the estimate follows the packets within a centimetre
  // The last pose the localization service decoded is the drone's (packed, quantized to mm).
  EXPECT_NEAR(*cf.log_value("locSrv.z"), truth.position_m.z(), 0.01);
  Band x;
  run_until(sim, 20.0, 18.0, [&] { x.add(truth.position_m.x()); });
  EXPECT_GT(x.lo, 0.45) << GetParam();
  EXPECT_LT(x.hi, 0.55) << GetParam();
  run_until(sim, 24.0);
  EXPECT_LT(truth.position_m.z(), 0.03);
  EXPECT_FALSE(truth.crashed);
  const RunResult r = sim.result();
  EXPECT_GT(r.radio.at(0).uplink.delivered, 2000);  // 100 Hz of poses, plus the commands
}

INSTANTIATE_TEST_SUITE_P(PidAndMellinger, KalmanOverRadio, ::testing::Values("pid", "mellinger"),
                         [](const auto& info) { return std::string(info.param); });

// The estimator knows only what the radio delivers: in an outage the localization service
// hears nothing and Kalman dead-reckons on the IMU, which drifts (a few cm over 2 s here,
// with the IMU's bias and noise), and snaps back when the poses return.
TEST(KalmanOverRadio, AnOutageLeavesTheEstimateOnTheImu) {
  dsl::Scenario s = testing::load(R"(
scenario "outage"
duration 9 s
seed 4
radio { latency constant(2 ms); outage from 5 s to 7 s }
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
)");
  Simulation sim(s, RunOptions{});
  fw::Crazyflie& cf = sim.firmware(0);
  const DroneTruth& truth = sim.world().truth(0);
  run_until(sim, 5.05);
  const double last_x = *cf.log_value("locSrv.x");
  double drift = 0;
  run_until(sim, 7.0, 5.05, [&] {
    EXPECT_EQ(*cf.log_value("locSrv.x"), last_x);  // nothing arrives
    const double ex = *cf.log_value("stateEstimate.x") - truth.position_m.x();
    const double ez = *cf.log_value("stateEstimate.z") - truth.position_m.z();
    drift = std::max(drift, std::hypot(ex, ez));
  });
  EXPECT_GT(drift, 0.002);  // the IMU alone is not the truth
  EXPECT_LT(drift, 0.15);   // but it holds the drone for 2 s
  run_until(sim, 8.0);
  EXPECT_NEAR(*cf.log_value("stateEstimate.x"), truth.position_m.x(), 0.01);
  EXPECT_NEAR(*cf.log_value("stateEstimate.z"), truth.position_m.z(), 0.01);
  EXPECT_FALSE(truth.crashed);
}

// A flow-deck drone without motion capture (Kalman on ToF and optical flow only) holds its
// position: altitude within 5 cm of 0.8 m (after the PID's takeoff overshoot) and within
// 35 cm of where it took off over 10 s. Its horizontal position is integrated velocity,
// so it has no bound in the long run. The drift is the sensors' noise (with
// `sensor_noise off` it holds exactly); seeds 8..13 drift 0.21..0.42 m over 16 s, more than
// a real Flow deck v2 over a textured floor (about 10-20 cm over 10 s), see docs/architecture.md.
TEST(FlowDeckFlight, HoldsPositionWithoutMotionCapture) {
  dsl::Scenario s = testing::load(R"(
scenario "flow deck hover"
duration 16 s
seed 8
positioning flowdeck
drone cf1 at (0.5, -0.3, 0) m
at 1 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.diagnostics().empty());
  fw::Crazyflie& cf = sim.firmware(0);
  ASSERT_STREQ(cf.stack().estimator().name(), "Kalman");
  EXPECT_EQ(*cf.param("deck.bcFlow2"), 1);
  const DroneTruth& truth = sim.world().truth(0);
  Band z, horizontal;
  run_until(sim, 16.0, 6.0, [&] {
    z.add(truth.position_m.z());
    horizontal.add(std::hypot(truth.position_m.x() - 0.5, truth.position_m.y() + 0.3));
  });
  EXPECT_GT(z.lo, 0.75);
  EXPECT_LT(z.hi, 0.86);
  EXPECT_LT(horizontal.hi, 0.35);
  // It never heard a motion-capture packet: the estimate is its own.
  EXPECT_EQ(*cf.log_value("locSrv.x"), 0.0);
  EXPECT_FALSE(truth.crashed);
}

// kalman_pred.* in flight: moving forward over the floor, the flow the deck measures
// (measNX, pixels per 10 ms sample) is k (vx R22 / h - wy) with k = Npix dt / aperture
// (35 x 0.01 / 0.71674), positive for +x; the filter's prediction (predNX) follows it.
TEST(FlowDeckFlight, PredictedFlowFollowsTheMeasuredFlow) {
  dsl::Scenario s = testing::load(R"(
scenario "flow deck move"
duration 9 s
seed 8
world { sensor_noise off }
positioning flowdeck
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
at 5 s: cf1.go_to(position: (1, 0, 0.8) m, duration: 3 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.diagnostics().empty());
  fw::Crazyflie& cf = sim.firmware(0);
  const DroneTruth& truth = sim.world().truth(0);
  double meas_x = 0, pred_x = 0, expected_x = 0, meas_y = 0, expected_y = 0;
  int n = 0;
  run_until(sim, 7.0, 6.0, [&] {  // mid-move: about 0.5 m/s
    meas_x += *cf.log_value("kalman_pred.measNX");
    pred_x += *cf.log_value("kalman_pred.predNX");
    meas_y += *cf.log_value("kalman_pred.measNY");
    const Eigen::Matrix3d r = truth.attitude.toRotationMatrix();
    const Eigen::Vector3d v_body = r.transpose() * truth.velocity_mps;
    expected_x += 35.0 * 0.01 / 0.71674 *
                  (v_body.x() * r(2, 2) / truth.position_m.z() - truth.omega_body_rps.y());
    expected_y += 35.0 * 0.01 / 0.71674 *
                  (v_body.y() * r(2, 2) / truth.position_m.z() + truth.omega_body_rps.x());
    ++n;
  });
  ASSERT_GT(n, 900);
  meas_x /= n, pred_x /= n, expected_x /= n, meas_y /= n, expected_y /= n;
  std::printf("flow x: measured %.4f px, from the truth %.4f, predicted %.4f; y %.4f, %.4f\n",
              meas_x, expected_x, pred_x, meas_y, expected_y);
  EXPECT_GT(expected_x, 0.2);  // it moves: 0.5 m/s at 0.8 m is 0.3 px a sample
  EXPECT_NEAR(meas_x, expected_x, 0.05 * expected_x);
  EXPECT_NEAR(meas_y, expected_y, 0.01);
  EXPECT_NEAR(pred_x, meas_x, 0.1 * meas_x);
}

// On complementary the drone holds altitude while it drifts horizontally: the estimate has
// no horizontal position (x = y = 0 whatever happens), so a push is never corrected.
TEST(ComplementaryFlight, HoldsAltitudeButNotPosition) {
  dsl::Scenario s = testing::load(R"(
scenario "complementary"
duration 12 s
seed 5
world { wind (0.3, 0, 0) m/s }
drone cf1 at (0, 0, 0) m { estimator complementary }
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.diagnostics().empty()) << sim.diagnostics()[0].message;
  fw::Crazyflie& cf = sim.firmware(0);
  ASSERT_STREQ(cf.stack().estimator().name(), "Complementary");
  const DroneTruth& truth = sim.world().truth(0);
  Band z;
  run_until(sim, 12.0, 6.0, [&] {
    z.add(truth.position_m.z());
    EXPECT_EQ(*cf.log_value("stateEstimate.x"), 0.0);
  });
  EXPECT_GT(z.lo, 0.85);
  EXPECT_LT(z.hi, 1.15);
  EXPECT_GT(std::abs(truth.position_m.x()), 0.2);  // blown away, uncorrected
}

// Perfect positioning: the true pose goes straight to Kalman (no radio); the hold is tight.
TEST(PerfectPositioning, KalmanOnTheTruePose) {
  dsl::Scenario s = testing::load(R"(
scenario "perfect"
duration 14 s
seed 6
positioning perfect
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
)");
  Simulation sim(s, RunOptions{});
  fw::Crazyflie& cf = sim.firmware(0);
  ASSERT_STREQ(cf.stack().estimator().name(), "Kalman");
  const DroneTruth& truth = sim.world().truth(0);
  Band z;
  run_until(sim, 14.0, 11.0, [&] { z.add(truth.position_m.z()); });
  EXPECT_GT(z.lo, 0.97);
  EXPECT_LT(z.hi, 1.03);
  EXPECT_EQ(sim.result().radio.at(0).uplink.delivered, 1);  // the takeoff; no motion capture
}

// No positioning at all: the firmware's automatic choice at boot (complementary: no deck
// asks for Kalman), stabilizer.estimator reads 1, and no motion capture is sent to it.
TEST(NoPositioning, FirmwareChoosesTheComplementaryEstimator) {
  dsl::Scenario s = testing::load(R"(
scenario "bare"
duration 4 s
seed 6
drone cf1 at (0, 0, 0) m { positioning none }
drone cf2 at (1, 0, 0) m { positioning none; estimator kalman }
drone cf3 at (2, 0, 0) m
at 1 s: cf1.takeoff(height: 0.5 m, duration: 2 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.diagnostics().empty());
  EXPECT_STREQ(sim.firmware(0).stack().estimator().name(), "Complementary");
  EXPECT_EQ(*sim.firmware(0).param("stabilizer.estimator"), 1);
  EXPECT_STREQ(sim.firmware(1).stack().estimator().name(), "Kalman");  // asked for
  EXPECT_STREQ(sim.firmware(2).stack().estimator().name(), "Kalman");  // motion capture
  run_until(sim, 4.0);
  const RunResult r = sim.result();
  EXPECT_EQ(r.radio.at(0).uplink.delivered, 1);  // the takeoff only
  EXPECT_EQ(r.radio.at(1).uplink.delivered, 0);
  EXPECT_GT(r.radio.at(2).uplink.delivered, 100);  // 100 Hz poses
  // It climbs on the barometer-and-accelerometer altitude estimate.
  EXPECT_GT(sim.world().truth(0).position_m.z(), 0.2);
}

// The error-state UKF (stabilizer.estimator = 3) on the flow deck, on the Simbody world:
// it averages its biases over the still second after the gyro calibration (about 2 s from
// boot), then takes off on its ToF, holds, steps 0.5 m and lands.
std::string ukf_flight(int seed, bool sensor_noise) {
  return R"(
scenario "ukf on a flow deck"
duration 16 s
seed )" + std::to_string(seed) +
         (sensor_noise ? "" : "\nworld { sensor_noise off }") + R"(
drone cf1 at (0, 0, 0) m { positioning flowdeck; estimator ukf }
at 3 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
at 8 s: cf1.go_to(position: (0.5, 0, 0.8) m, duration: 2 s)
at 13 s: cf1.land(duration: 2 s)
)";
}

struct UkfFlight {
  Band z, z_err, xy, x, x_est;
  double landed_z = 0, nan = 0, rt_pred = 0;
  bool initialized_before_takeoff = false, crashed = false;
};

UkfFlight fly_ukf(int seed, bool sensor_noise) {
  UkfFlight f;
  dsl::Scenario s = testing::load(ukf_flight(seed, sensor_noise));
  Simulation sim(s, RunOptions{});
  EXPECT_TRUE(sim.diagnostics().empty());
  fw::Crazyflie& cf = sim.firmware(0);
  EXPECT_STREQ(cf.stack().estimator().name(), "Error State UKF");
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 3);
  const DroneTruth& truth = sim.world().truth(0);
  run_until(sim, 2.9);
  f.initialized_before_takeoff = cf.stack().estimator_ukf.initializedNav;
  run_until(sim, 8.0, 6.0, [&] {
    f.z.add(truth.position_m.z());
    f.z_err.add(std::abs(*cf.log_value("stateEstimate.z") - truth.position_m.z()));
    f.xy.add(std::hypot(truth.position_m.x(), truth.position_m.y()));
  });
  run_until(sim, 13.0, 11.5, [&] {
    f.x.add(truth.position_m.x());
    f.x_est.add(*cf.log_value("stateEstimate.x"));
  });
  run_until(sim, 16.0);
  f.landed_z = truth.position_m.z();
  f.nan = *cf.log_value("navFilter.nanCounter");
  f.rt_pred = *cf.log_value("ukf.rtPred");
  f.crashed = truth.crashed;
  return f;
}

// Without sensor noise the flight shows the UKF's flow model: 30 pixels over 4.2 deg reads
// the deck's counts 1.19 times larger than Kalman's model (35 pixels over 41 deg, 10 counts
// a pixel), which the simulated deck follows (as the real deck's counts do, by Kalman's
// calibration), so it believes it moves 1.19 times farther than it does and the 0.5 m step
// comes up short: measured 0.419 m flown while it believes 0.497 m. Height is the ToF's.
TEST(UkfFlowDeckFlight, WithoutNoiseAStepComesUpShortByItsFlowScale) {
  const UkfFlight f = fly_ukf(3, false);
  EXPECT_TRUE(f.initialized_before_takeoff);
  EXPECT_GT(f.z.lo, 0.84);  // the PID settles from its takeoff overshoot: 0.849..0.860
  EXPECT_LT(f.z.hi, 0.87);
  EXPECT_LT(f.z_err.hi, 0.002);
  EXPECT_LT(f.xy.hi, 0.002);
  EXPECT_NEAR(f.x_est.hi, 0.5, 0.01);
  EXPECT_NEAR(f.x.hi, 0.5 / 1.19, 0.015);
  EXPECT_LT(f.landed_z, 0.03);
  EXPECT_EQ(f.nan, 0);
  EXPECT_NEAR(f.rt_pred, 100, 1);  // Hz
  EXPECT_FALSE(f.crashed);
}

class UkfFlowDeckNoisy : public ::testing::TestWithParam<int> {};

// With the sensors' noise the flow deck makes the hover wander, as it does Kalman's (the
// same seed flies Kalman within about the same bands). Measured over seeds 3, 4, 5: height
// 0.850..0.865 m with the estimate within 6 mm of it, 4..9 cm from the start during the
// hold, and after the step 0.29..0.49 m flown while it believes 0.41..0.58 m.
TEST_P(UkfFlowDeckNoisy, TakeoffHoldStepLand) {
  const UkfFlight f = fly_ukf(GetParam(), true);
  EXPECT_TRUE(f.initialized_before_takeoff);
  EXPECT_GT(f.z.lo, 0.83);
  EXPECT_LT(f.z.hi, 0.89);
  EXPECT_LT(f.z_err.hi, 0.012);
  EXPECT_LT(f.xy.hi, 0.15);
  EXPECT_GT(f.x.lo, 0.2);
  EXPECT_LT(f.x.hi, 0.6);
  EXPECT_GT(f.x_est.lo, 0.35);
  EXPECT_LT(f.x_est.hi, 0.65);
  EXPECT_LT(f.landed_z, 0.03);
  EXPECT_EQ(f.nan, 0);
  EXPECT_FALSE(f.crashed);
}

INSTANTIATE_TEST_SUITE_P(Seeds, UkfFlowDeckNoisy, ::testing::Values(3, 4, 5));

// stabilizer.estimator written at run time, as a client does: Kalman to the UKF on the
// ground (it restarts, averages its biases, then flies), and back to Kalman after landing
// (which restarts at kalman.initialX/Y/Z; the UKF no longer runs). Measured: the UKF holds
// 0.850..0.861 m, Kalman after it 0.842..0.854 m.
TEST(UkfFlowDeckFlight, SwitchToThreeAndBackAtRunTime) {
  dsl::Scenario s = testing::load(R"(
scenario "switch to the ukf and back"
duration 26 s
seed 3
drone cf1 at (0, 0, 0) m { positioning flowdeck }
at 4 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
at 9 s: cf1.land(duration: 2 s)
at 17 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
at 23 s: cf1.land(duration: 2 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.diagnostics().empty());
  fw::Crazyflie& cf = sim.firmware(0);
  const fw::EstimatorUkf& ukf = cf.stack().estimator_ukf;
  ASSERT_STREQ(cf.stack().estimator().name(), "Kalman");
  const DroneTruth& truth = sim.world().truth(0);
  run_until(sim, 1.5);
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 3));
  run_until(sim, 1.6);
  EXPECT_STREQ(cf.stack().estimator().name(), "Error State UKF");
  EXPECT_FALSE(ukf.initializedNav);  // averaging its biases
  run_until(sim, 3.9);
  EXPECT_TRUE(ukf.initializedNav);
  Band z_ukf;
  run_until(sim, 9.0, 7.0, [&] { z_ukf.add(truth.position_m.z()); });
  run_until(sim, 13.0);
  ASSERT_TRUE(cf.set_param("stabilizer.estimator", 2));
  run_until(sim, 13.1);
  EXPECT_STREQ(cf.stack().estimator().name(), "Kalman");
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 2);
  float frozen[fw::EstimatorUkf::kNav];
  std::copy(std::begin(ukf.stateNav), std::end(ukf.stateNav), frozen);
  Band z_kalman;
  run_until(sim, 23.0, 21.0, [&] { z_kalman.add(truth.position_m.z()); });
  EXPECT_GT(z_ukf.lo, 0.82);
  EXPECT_LT(z_ukf.hi, 0.89);
  EXPECT_GT(z_kalman.lo, 0.82);
  EXPECT_LT(z_kalman.hi, 0.89);
  EXPECT_TRUE(std::equal(std::begin(frozen), std::end(frozen), std::begin(ukf.stateNav)));
  run_until(sim, 26.0);
  EXPECT_LT(truth.position_m.z(), 0.03);
  EXPECT_FALSE(truth.crashed);
}

// scenarios/estimators/ukf_flowdeck.scn, the suite's UKF flight: it passes, flies the same
// report twice (byte for byte, timing aside), and fails, naming cf1, when cf1 breaks it:
// with its ToF gate shut (no ToF and so no flow fused: it dead-reckons on the IMU and the
// barometer) or its error state never folded back (ukf.useNavFilter = 0), it misses the
// step box and leaves the fence; sent too far, likewise.
std::string ukf_scenario_file() {
  std::ifstream in(std::string(CRAZYSIM_SOURCE_DIR) + "/scenarios/estimators/ukf_flowdeck.scn");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(UkfFlowDeckScenario, PassesAndFailsWhenItsDroneBreaksIt) {
  const std::string text = ukf_scenario_file();
  ASSERT_FALSE(text.empty());
  const RunResult r = testing::fly(text);
  ASSERT_EQ(r.expectations.size(), 6u);
  for (const auto& e : r.expectations) EXPECT_EQ(e.verdict, Verdict::Pass) << e.name;
  RunResult again = testing::fly(text);
  again.timing = r.timing;
  EXPECT_EQ(report::json_report({r}), report::json_report({again}));

  const std::string mutants[] = {
      replaced(text, "  estimator ukf\n", "  estimator ukf\n  param \"ukf.qualityGateTof\" = 0\n"),
      replaced(text, "  estimator ukf\n", "  estimator ukf\n  param \"ukf.useNavFilter\" = 0\n"),
      replaced(text, "go_to(position: (0.5, 0, 0.8) m", "go_to(position: (0.9, 0, 0.8) m"),
  };
  for (const std::string& m : mutants) {
    const RunResult broken = testing::fly(m);
    int failed = 0;
    for (const auto& e : broken.expectations) {
      if (e.verdict != Verdict::Fail) continue;
      ++failed;
      EXPECT_EQ(e.worst_drones, std::vector<std::string>{"cf1"}) << e.name;
    }
    EXPECT_GE(failed, 2) << m;
    EXPECT_EQ(broken.verdict, Verdict::Fail) << m;
  }
}

}  // namespace
}  // namespace crazysim::rt
