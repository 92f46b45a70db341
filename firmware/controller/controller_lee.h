// The Lee controller (controller_lee.c, stabilizer.controller = 5): geometric tracking on
// SE(3) (Lee, Leok, McClamroch, CDC 2010) at 500 Hz. Unlike Mellinger it uses the
// angular-velocity error against the desired body rates (from the setpoint's jerk and yaw
// rate) and the gyroscopic term w x Jw; its output is force and torque in SI units.
#pragma once

#include "firmware/controller/controller.h"
#include "firmware/math3d.h"

namespace crazysim::fw {

class Registry;

class ControllerLee final : public Controller {
 public:
  // mass_kg: CF_MASS of the platform; max_thrust_n: powerDistributionGetMaxThrust()
  // (four motors at their THRUST_MAX), used when a setpoint gives thrust in PWM counts.
  ControllerLee(float mass_kg, float max_thrust_n) : mass(mass_kg), max_thrust_n_(max_thrust_n) {}

  void init() override { reset(); }  // controllerLeeInit in the firmware: gains kept
  bool test() override { return true; }
  void update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
              const state_t* state, std::uint32_t tick) override;
  const char* name() const override { return "Lee"; }
  void register_params(Registry& r);
  void reset();  // controllerLeeReset: the integrators
  float max_thrust_n() const { return max_thrust_n_; }

  float mass;                                           // kg
  float thrustSi = 0;                                   // N (logged)
  Vec3 J{16.571710e-6f, 16.655602e-6f, 29.261652e-6f};  // kg m^2 (Foerster, ETHZ)
  Vec3 Kpos_P{7.0f, 7.0f, 7.0f};
  float Kpos_P_limit = 100;
  Vec3 Kpos_D{4.0f, 4.0f, 4.0f};
  float Kpos_D_limit = 100;
  Vec3 Kpos_I{0, 0, 0};
  float Kpos_I_limit = 2;  // a param; the real controller does not apply it
  Vec3 i_error_pos, p_error, v_error;
  Vec3 KR{0.007f, 0.007f, 0.008f};
  Vec3 Komega{0.00115f, 0.00115f, 0.002f};
  Vec3 KI{0.03f, 0.03f, 0.03f};
  Vec3 i_error_att;
  // Logged.
  Vec3 rpy, rpy_des;  // rad
  Mat33 R_des;
  Vec3 omega, omega_r;  // rad/s
  Vec3 u;               // N m

 private:
  float max_thrust_n_;
};

}  // namespace crazysim::fw
