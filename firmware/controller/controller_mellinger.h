// The Mellinger controller (controller_mellinger.c): geometric tracking on SO(3), all at
// 500 Hz, to legacy commands. Position setpoints (mode.x absolute) fly the full state;
// roll and pitch absolute with the thrust given (manual flight) fly that attitude; any
// other combination hovers level at the setpoint's z with the current heading (velocity,
// altitude-hold and rate setpoints: the real controller follows none of them).
#pragma once

#include "firmware/controller/controller.h"

namespace crazysim::fw {

class Registry;

class ControllerMellinger final : public Controller {
 public:
  explicit ControllerMellinger(float mass_kg = 0.029f) : mass(mass_kg) {}
  void init() override;
  bool test() override { return true; }
  void update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
              const state_t* state, std::uint32_t tick) override;
  const char* name() const override { return "Mellinger"; }
  void register_params(Registry& r);

  float mass;                    // kg, CF_MASS: the vehicle mass the feed-forward assumes
  float massThrust = 132000.0f;  // PWM counts per newton of collective thrust
  // Position (m) and its integral.
  float kp_xy = 0.4f, kd_xy = 0.2f, ki_xy = 0.05f, i_range_xy = 2.0f;
  float kp_z = 1.25f, kd_z = 0.4f, ki_z = 0.05f, i_range_z = 0.4f;
  // Attitude.
  float kR_xy = 70000.0f, kw_xy = 20000.0f, ki_m_xy = 0.0f, i_range_m_xy = 1.0f;
  float kR_z = 60000.0f, kw_z = 12000.0f, ki_m_z = 500.0f, i_range_m_z = 1500.0f;
  float kd_omega_rp = 200.0f;

  // Logged.
  float cmd_thrust = 0, cmd_roll = 0, cmd_pitch = 0, cmd_yaw = 0;
  float r_roll = 0, r_pitch = 0, r_yaw = 0, accelz = 0;
  float zdx = 0, zdy = 0, zdz = 0;  // desired body z axis
  float i_err_x = 0, i_err_y = 0, i_err_z = 0;

  // The attitude integrals and the D term's memory (the real struct's names; public for
  // the SDK's caller-owned controllerMellinger_t).
  float i_error_m_x = 0, i_error_m_y = 0, i_error_m_z = 0;
  float prev_omega_roll = 0, prev_omega_pitch = 0;
  float prev_setpoint_omega_roll = 0, prev_setpoint_omega_pitch = 0;
};

}  // namespace crazysim::fw
