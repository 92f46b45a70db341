// The real flight stack closed around the Simbody world, with the real estimators: every
// controller on Kalman fed by motion capture (EXT_POSE, 100 Hz, noise and latency), and the
// complementary estimator without positioning. The packets go straight from the motion
// capture to the firmware (no radio), so what is tested is firmware + physics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "tests/runtime/sim/closed_loop_rig.h"

namespace crazysim::rt {
namespace {

using closed_loop::Band;
using closed_loop::go_to;
using closed_loop::land;
using closed_loop::Rig;
using closed_loop::takeoff;

class KalmanMocap : public ::testing::TestWithParam<int> {};

// Every controller of stabilizer.controller (1 PID, 2 Mellinger, 3 INDI, 4 Brescianini,
// 5 Lee): after takeoff to 1 m the altitude holds within 3 cm; a 0.5 m go_to settles
// within 5 cm (INDI: 7 cm, see below); landing stops the motors.
TEST_P(KalmanMocap, TakeoffHoldGoToLand) {
  Rig rig(fw::BootEstimator::Kalman, GetParam(), true);
  rig.run_s(1.0);
  ASSERT_STREQ(rig.cf->stack().estimator().name(), "Kalman");
  rig.cf->receive(takeoff(1.0f, 2.0f));
  // The PID overshoots the takeoff by about 8 cm and settles over seconds: thrustBase
  // (36000) is below the hover thrust of this airframe, so the z integrators wind up while
  // the takeoff lags. Mellinger (mass feed-forward) does not. Hold is judged after that.
  rig.run_s(12.0);
  Band z;
  for (int i = 0; i < 3000; ++i) {
    rig.tick();
    z.add(rig.truth().position_m.z());
  }
  EXPECT_GT(z.lo, 0.97) << rig.cf->stack().controller().name();
  EXPECT_LT(z.hi, 1.03) << rig.cf->stack().controller().name();
  rig.cf->receive(go_to(0.5f, 0.0f, 1.0f, 2.0f));
  rig.run_s(4.0);
  Band x;
  for (int i = 0; i < 1000; ++i) {
    rig.tick();
    x.add(rig.truth().position_m.x());
  }
  // INDI settles 3-5 cm short (measured 0.439-0.475 m from 4 to 12 s after the go_to): its
  // outer loop is P on position and velocity over the accelerometer's measured
  // acceleration, so the simulated BMI088's bias (up to 20 mg, not calibrated out) holds
  // an offset of bias / (K_xi K_dxi). The others settle within 2 cm.
  const double tol = GetParam() == 3 ? 0.07 : 0.05;
  EXPECT_GT(x.lo, 0.5 - tol) << rig.cf->stack().controller().name();
  EXPECT_LT(x.hi, 0.5 + tol) << rig.cf->stack().controller().name();
  rig.cf->receive(land(2.0f));
  rig.run_s(3.0);
  EXPECT_LT(rig.truth().position_m.z(), 0.03);
  for (auto m : rig.cf->motor_pwm()) EXPECT_EQ(m, 0);
}

std::string controller_label(const ::testing::TestParamInfo<int>& info) {
  static const char* const names[] = {"", "Pid", "Mellinger", "Indi", "Brescianini", "Lee"};
  return names[info.param];
}
INSTANTIATE_TEST_SUITE_P(AllControllers, KalmanMocap, ::testing::Values(1, 2, 3, 4, 5),
                         controller_label);

// Switching controllers in flight by writing stabilizer.controller, as a client would:
// each switch initialises the new controller and the drone keeps hovering. Measured
// (seed 7): the first switch into INDI sags 11 cm (its outer loop's thrust state starts
// from zero, as on the real firmware, which warns that its init is not meant for flight);
// later switches into INDI keep that state and stay within 1.5 cm; switching to PID sags
// 4 cm (its integrators restart below the hover thrust); the others stay within 2.5 cm.
TEST(ControllerSwitch, InFlightEveryControllerKeepsHovering) {
  Rig rig(fw::BootEstimator::Kalman, 1, true);
  rig.run_s(1.0);
  rig.cf->receive(takeoff(1.0f, 2.0f));
  rig.run_s(12.0);
  const char* names[] = {"", "PID", "Mellinger", "INDI", "Brescianini", "Lee"};
  bool first_indi = true;
  for (int c : {2, 3, 4, 5, 1, 5, 4, 3, 2, 1}) {
    ASSERT_TRUE(rig.cf->set_param("stabilizer.controller", c));
    Band z, xy;
    for (int i = 0; i < 4000; ++i) {
      rig.tick();
      z.add(rig.truth().position_m.z());
      xy.add(std::hypot(rig.truth().position_m.x(), rig.truth().position_m.y()));
    }
    EXPECT_STREQ(rig.cf->stack().controller().name(), names[c]);
    const double sag = c == 3 && first_indi ? 0.15 : (c == 1 ? 0.06 : 0.03);
    if (c == 3) first_indi = false;
    EXPECT_GT(z.lo, 1.0 - sag) << names[c];
    EXPECT_LT(z.hi, 1.03) << names[c];
    EXPECT_LT(xy.hi, 0.05) << names[c];
  }
  EXPECT_GT(rig.truth().position_m.z(), 0.97);
}

// Without positioning the complementary estimator holds altitude (barometer) but knows no
// horizontal position: its estimate stays at x = y = 0 whatever the drone does.
TEST(Complementary, HoldsAltitudeWithoutHorizontalPosition) {
  Rig rig(fw::BootEstimator::Complementary, 1, false);
  rig.run_s(1.0);
  rig.cf->receive(takeoff(1.0f, 2.0f));
  rig.run_s(6.0);
  Band z;
  for (int i = 0; i < 3000; ++i) {
    rig.tick();
    z.add(rig.truth().position_m.z());
  }
  EXPECT_GT(z.lo, 0.85);
  EXPECT_LT(z.hi, 1.15);
  EXPECT_EQ(*rig.cf->log_value("stateEstimate.x"), 0.0);
  EXPECT_EQ(*rig.cf->log_value("stateEstimate.y"), 0.0);
}

// A setpoint stream that stops: level out at 500 ms, motors cut at 2 s (then Locked).
TEST(CommanderWatchdog, StreamStopsLevelOutThenCut) {
  Rig rig(fw::BootEstimator::Kalman, 1, true);
  rig.run_s(1.0);
  rig.cf->receive(takeoff(1.0f, 2.0f));
  rig.run_s(4.0);
  // Stream position setpoints (port 7 type 7) at 100 Hz for 1 s, then silence.
  std::vector<std::uint8_t> b = {7};
  for (float f : {0.0f, 0.0f, 1.0f, 0.0f}) {
    std::uint8_t t[4];
    std::memcpy(t, &f, 4);
    for (std::uint8_t byte : t) b.push_back(byte);  // (insert: GCC 12 -Wstringop-overflow)
  }
  const auto sp = fw::CrtpPacket::make(fw::CrtpPort::GenericSetpoint, 0, b.data(), b.size());
  for (int i = 0; i < 100; ++i) {
    rig.cf->receive(sp);
    rig.run_s(0.01);
  }
  const auto& sup = rig.cf->stack().supervisor;
  rig.run_s(0.45);
  EXPECT_EQ(sup.state(), fw::supervisorStateFlying);
  rig.run_s(0.1);
  EXPECT_EQ(sup.state(), fw::supervisorStateWarningLevelOut);
  EXPECT_NEAR(rig.truth().position_m.z(), 1.0, 0.1);  // z kept while levelling out
  rig.run_s(1.4);
  EXPECT_GT(rig.cf->motor_pwm()[0], 0);
  rig.run_s(0.15);
  for (auto m : rig.cf->motor_pwm()) EXPECT_EQ(m, 0);
  EXPECT_TRUE(sup.is_locked());
  rig.run_s(1.0);
  EXPECT_LT(rig.truth().position_m.z(), 0.05);  // it fell
}

}  // namespace
}  // namespace crazysim::rt
