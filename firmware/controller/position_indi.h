// The INDI outer loop (position_controller_indi.c): position and velocity P loops to a
// linear acceleration reference, then an incremental inversion of the thrust-vector
// model (a Moore-Penrose inverse of its 3x3 G matrix) to roll/pitch angles and a thrust
// for the inner INDI loop. Works in NED; runs at the attitude rate (500 Hz).
#pragma once

#include "firmware/filter.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class Registry;

class PositionIndi {
 public:
  struct Vectr {
    float x = 0, y = 0, z = 0;
  };
  struct Angles {
    float phi = 0, theta = 0, psi = 0;
  };

  // positionControllerINDIInit: the filters from filt_cutoff, from zero.
  void init();
  // One outer-loop step: writes roll (rad), pitch (rad, nose up) and thrust (PWM counts)
  // for the inner loop into ref (x, y, z).
  void update(const sensorData_t* sensors, const setpoint_t* setpoint, const state_t* state,
              Vectr* ref);
  void register_params(Registry& r);

  // Gains (posCtrlIndi.*).
  float K_xi_x = 1.0f, K_xi_y = 1.0f, K_xi_z = 1.0f;     // position, 1/s
  float K_dxi_x = 5.0f, K_dxi_y = 5.0f, K_dxi_z = 5.0f;  // velocity, 1/s
  float K_thr = 0.00024730f;                             // thrust mapping, (m/s^2) per PWM count
  float pq_clamp = 10.0f;                                // deg, roll/pitch command limit

  // The real IndiOuterVariables.
  SecondOrderLowPass ddxi[3], ang[3], thr[3];
  float filt_cutoff = 8.0f;          // Hz (POSITION_INDI_FILT_CUTOFF)
  float act_dyn_posINDI = 0.03149f;  // STABILIZATION_INDI_ACT_DYN_P
  Vectr linear_accel_ref, linear_accel_err, linear_accel_s, linear_accel_f, linear_accel_ft;
  Angles attitude_s, attitude_f, attitude_c;
  float phi_tilde = 0, theta_tilde = 0, T_tilde = 0;
  float T_inner = 0, T_inner_f = 0, T_incremented = 0;

  // Logged reference and state copies.
  Vectr positionRef, velocityRef;
  float velS_x = 0, velS_y = 0, velS_z = 0;

 private:
  float posS_x_ = 0, posS_y_ = 0, posS_z_ = 0;
};

}  // namespace crazysim::fw
