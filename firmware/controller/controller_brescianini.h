// The Brescianini controller (controller_brescianini.c, stabilizer.controller = 4):
// "Nonlinear quadrocopter attitude control" (Brescianini, Hehn, D'Andrea, ETH 2013).
// At 100 Hz: second-order position/velocity loops to a desired acceleration, a fair
// thrust reduction past the collective limit, a reduced and a full attitude error mixed
// by `mixing_factor`, body-rate commands with a turn-around heuristic and rate limits.
// At 1 kHz: the body-rate loop (inertia times rate error over a time constant). Force
// and torque output in SI units. Its parameter group is `ctrlAtt`.
#pragma once

#include "firmware/controller/controller.h"
#include "firmware/math3d.h"

namespace crazysim::fw {

class Registry;

class ControllerBrescianini final : public Controller {
 public:
  explicit ControllerBrescianini(float mass_kg);

  // As the real init: nothing is reset (its module state survives a switch).
  void init() override {}
  bool test() override { return true; }
  void update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
              const state_t* state, std::uint32_t tick) override;
  const char* name() const override { return "Brescianini"; }
  void register_params(Registry& r);

  // The real module's tuning (time constants s, damping, accelerations m/s^2, rates rad/s).
  float tau_xy = 0.3f, zeta_xy = 0.85f;
  float tau_z = 0.3f, zeta_z = 0.85f;
  float tau_rp = 0.25f;
  float mixing_factor = 1.0f;
  float tau_rp_rate = 0.015f, tau_yaw_rate = 0.0075f;
  float coll_min = 1, coll_max = 18;
  float thrust_reduction_fairness = 0.25f;
  float omega_rp_max = 30, omega_yaw_max = 10;
  float heuristic_rp = 12, heuristic_yaw = 5;
  Mat33 inertia;  // kg m^2, CRAZYFLIE_INERTIA

  // Module state kept between calls (the real function's statics).
  float control_omega[3] = {0, 0, 0};  // rad/s
  Vec3 control_torque;                 // N m
  float control_thrust = 0;            // m/s^2 (collective acceleration)

 private:
  float mass_kg_;  // CF_MASS
};

}  // namespace crazysim::fw
