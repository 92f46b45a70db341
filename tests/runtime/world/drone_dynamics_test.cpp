#include "runtime/world/drone_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::rt {
namespace {

// The share of a step reached after `t` seconds of a first-order lag with constant tau.
double step_response_share(const Airframe& af, double from_v, double to_v, double t_s) {
  MotorState m;
  for (auto& t : m.thrust_N) t = af.thrust.thrust_N(from_v);
  const std::array<double, 4> cmd = {to_v, to_v, to_v, to_v};
  const double dt = 0.5e-3;  // 12.5 ms is 25 of these
  const int steps = static_cast<int>(std::lround(t_s / dt));
  for (int i = 0; i < steps; ++i) step_motors(af, cmd, {1, 1, 1, 1}, dt, m);
  const double a = af.thrust.thrust_N(from_v), b = af.thrust.thrust_N(to_v);
  return (m.thrust_N[0] - a) / (b - a);
}

TEST(DroneDynamics, RotorLagStepResponseHasItsTimeConstants) {
  const Airframe& af = airframe(DroneModel::Cf21);
  // After t a first-order lag has covered 1 - exp(-t / tau) of the step.
  for (double t : {0.005, 0.0125, 0.025, 0.05}) {
    EXPECT_NEAR(step_response_share(af, 1.0, 3.0, t), 1 - std::exp(-t / 0.0125), 1e-9) << t;
  }
  for (double t : {0.010, 0.025, 0.05, 0.1}) {
    EXPECT_NEAR(step_response_share(af, 3.0, 1.0, t), 1 - std::exp(-t / 0.025), 1e-9) << t;
  }
  EXPECT_NEAR(step_response_share(af, 1.0, 3.0, 0.0125), 0.632, 0.001);
  EXPECT_NEAR(step_response_share(af, 3.0, 1.0, 0.025), 0.632, 0.001);
}

TEST(DroneDynamics, ThrustCurveIsTheFirmwareCubic) {
  const Airframe& af = airframe(DroneModel::Cf21);
  const double v = 3.0;
  // platform_defaults_cf2.h's 2.1+ coefficients.
  EXPECT_NEAR(af.thrust.thrust_N(v),
              -0.02476537915958403 + 0.06523793527519485 * v - 0.026792504967750107 * v * v +
                  0.006776789303971145 * v * v * v,
              1e-12);
  EXPECT_EQ(af.thrust.thrust_N(0.0), 0.0);  // the cubic is negative there: no pull
}

TEST(DroneDynamics, YawTorqueIsThrustToTorqueTimesThrust) {
  const Airframe& af = airframe(DroneModel::Cf21);
  MotorState m;
  m.mean_thrust_N = {0.1, 0, 0, 0};  // M1, counter-clockwise
  Environment env;
  env.ground = false;
  BodyKinematics k;
  k.position_m = {0, 0, 1};
  const BodyLoads l = compute_loads(af, env, GroundContact{}, k, m, AirAtDrone{}, false);
  EXPECT_NEAR(l.torque_world_Nm.z(), -af.thrust.thrust2torque_m * 0.1, 1e-12);
  const double d = 0.046 * std::sqrt(0.5);
  EXPECT_NEAR(l.torque_world_Nm.x(), -d * 0.1, 1e-12);  // M1 is on the right (y < 0)
  EXPECT_NEAR(l.torque_world_Nm.y(), -d * 0.1, 1e-12);  // and in front (x > 0)
  EXPECT_NEAR(l.force_world_N.z(), 0.1 - af.mass_kg * env.gravity_mps2, 1e-12);
}

}  // namespace
}  // namespace crazysim::rt

namespace crazysim::rt {
namespace {

TEST(DroneDynamics, GroundEffectAddsThrustCloseToTheFloorOnly) {
  EXPECT_NEAR(ground_effect_factor(0.0235, 0.0235), 1 / (1 - 1.0 / 16), 1e-12);
  EXPECT_DOUBLE_EQ(ground_effect_factor(1.0, 0.0235), 1.0);
  EXPECT_NEAR(ground_effect_factor(0.0, 0.0235), 1 / (1 - 0.25), 1e-12);  // bounded
  EXPECT_LT(ground_effect_factor(0.1, 0.0235), 1.005);
}

TEST(DroneDynamics, ObstacleTopCarriesTheDrone) {
  const Airframe& af = airframe(DroneModel::Cf21);
  Environment env;
  env.ground = false;
  env.obstacles.push_back(Shape::box({-1, -1, 0}, {1, 1, 0.5}));
  BodyKinematics k;
  k.position_m = {0, 0, 0.5 + af.foot_depth_m - 0.001};  // feet 1 mm into the top
  const BodyLoads l = compute_loads(af, env, GroundContact{}, k, MotorState{}, AirAtDrone{}, true);
  EXPECT_TRUE(l.on_ground);
  EXPECT_NEAR(l.force_world_N.z(), 4 * 500 * 0.001 - af.mass_kg * 9.81, 1e-9);
}

}  // namespace
}  // namespace crazysim::rt
