// Identifies the attitude time constant of the simulated drone (firmware attitude and rate
// loops, motors with their lag, Simbody rigid body) from a roll and a pitch step commanded
// by legacy setpoints, as the MPC commands it, and checks the MPC model's tau against it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "runtime/client/packets.h"
#include "runtime/ground/mpc/model.h"
#include "runtime/ground/mpc/pose_filter.h"
#include "runtime/ground/mpc/rpyt.h"
#include "runtime/ground/mpc/solver.h"
#include "tests/runtime/ground/one_drone_bench.h"

namespace crazysim::rt::mpc {
namespace {

// Least-squares tau of a first-order step response y(t) = A (1 - exp(-t / tau)), with the
// final value A taken from the data, over a grid of candidate taus.
double fit_tau(const std::vector<double>& t, const std::vector<double>& y, double target) {
  double best_tau = 0, best = 1e300;
  for (double tau = 0.01; tau <= 0.3; tau += 0.0005) {
    double e = 0;
    for (size_t i = 0; i < t.size(); ++i) {
      const double m = target * (1 - std::exp(-t[i] / tau));
      e += (y[i] - m) * (y[i] - m);
    }
    if (e < best) {
      best = e;
      best_tau = tau;
    }
  }
  return best_tau;
}

struct StepResult {
  double tau_s = 0;
  double rise63_s = 0;
  double final_rad = 0;
};

// Takes off with the high-level commander, then holds hover by legacy setpoints and steps
// roll (axis 0) or pitch (axis 1) to `step_rad`.
StepResult step_response(int axis, double step_rad) {
  test_support::OneDroneBench b;
  // The high-level commander is blocked until the supervisor is ready to fly (160 ms).
  for (int i = 0; i < 200; ++i) {
    b.tick();
    b.cf->outbox().clear();
  }
  b.cf->receive(client::packets::hl_takeoff(1.0, 2.0));
  for (int i = 0; i < 4000; ++i) {
    b.tick();
    b.cf->outbox().clear();
  }
  EXPECT_NEAR(b.truth().position_m.z(), 1.0, 0.1);
  const double mass = 0.029;  // the cf21 preset
  const ThrustMapConfig map;
  const auto hover = thrust_to_pwm(mass * 9.81, map);
  b.cf->receive(client::packets::setpoint_rpyt(0, 0, 0, 0));  // unlock
  const auto thrust = thrust_to_pwm(mass * 9.81 / std::cos(step_rad), map);
  std::vector<double> ts, ys;
  StepResult r;
  for (int i = 0; i < 600; ++i) {
    const bool stepped = i >= 100;
    const double roll = stepped && axis == 0 ? step_rad : 0;
    const double pitch = stepped && axis == 1 ? step_rad : 0;
    if (i % 10 == 0)  // 100 Hz, as the MPC sends
      b.cf->receive(attitude_setpoint(roll, pitch, 0, stepped ? thrust : hover));
    b.tick();
    b.cf->outbox().clear();
    const Eigen::Vector3d rpy = euler_zyx(b.truth().attitude);
    if (stepped) {
      ts.push_back((i - 100 + 1) * 1e-3);
      ys.push_back(rpy[axis]);
      if (r.rise63_s == 0 && std::abs(rpy[axis]) >= 0.632 * std::abs(step_rad))
        r.rise63_s = ts.back();
    }
  }
  r.final_rad = ys.back();
  // Fit over the first 0.4 s after the step (the response has settled by then).
  ts.resize(400);
  ys.resize(400);
  r.tau_s = fit_tau(ts, ys, step_rad);
  return r;
}

TEST(TauIdentification, AttitudeStepOfFirmwareAndPhysicsMatchesTheModel) {
  const double step = 10 * kDeg;
  const StepResult roll = step_response(0, step);
  const StepResult pitch = step_response(1, step);
  std::printf(
      "identified attitude tau: roll %.3f s (63%% rise %.3f s, final %.2f deg), "
      "pitch %.3f s (63%% rise %.3f s, final %.2f deg); model tau %.3f s\n",
      roll.tau_s, roll.rise63_s, roll.final_rad / kDeg, pitch.tau_s, pitch.rise63_s,
      pitch.final_rad / kDeg, ModelConfig{}.tau_roll_s);
  // The sign convention of the wire: a positive model roll/pitch is reached, not its opposite.
  EXPECT_NEAR(roll.final_rad, step, 0.25 * step);
  EXPECT_NEAR(pitch.final_rad, step, 0.25 * step);
  // With the default PID gains the attitude loop is about 1 / kp_attitude = 1 / (6 /s): the
  // simulated drone is slower than the paper's tau of 0.08 s.
  EXPECT_GT(roll.tau_s, 0.11);
  EXPECT_LT(roll.tau_s, 0.19);
  EXPECT_NEAR(pitch.tau_s, roll.tau_s, 0.02);
  // The tau the ground station's MPC uses for simulated drones is the identified one.
  EXPECT_NEAR(kSimulatedAttitudeTau_s, roll.tau_s, 0.2 * roll.tau_s);
  EXPECT_NEAR(kSimulatedAttitudeTau_s, pitch.tau_s, 0.2 * pitch.tau_s);
}

}  // namespace
}  // namespace crazysim::rt::mpc
