/* The built-in Mellinger controller, callable from an app (controller_mellinger.h). The
 * `Firmware` entry points drive the drone's own instance (params `ctrlMel.*`). The
 * variants over a caller-owned controllerMellinger_t run the same controller on the
 * caller's struct: controllerMellingerInit copies the drone's instance (its gains, as the
 * real one copies its firmware instance) and clears the integrals. */
#ifndef __CONTROLLER_MELLINGER_H__
#define __CONTROLLER_MELLINGER_H__

#include "math3d.h"
#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef struct {
  float mass;       /* kg */
  float massThrust; /* PWM counts per N */

  /* XY position PID */
  float kp_xy;
  float kd_xy;
  float ki_xy;
  float i_range_xy;

  /* Z position PID */
  float kp_z;
  float kd_z;
  float ki_z;
  float i_range_z;

  /* Attitude (roll, pitch) */
  float kR_xy;
  float kw_xy;
  float ki_m_xy;
  float i_range_m_xy;

  /* Yaw */
  float kR_z;
  float kw_z;
  float ki_m_z;
  float i_range_m_z;

  /* Roll and pitch angular velocity D gain */
  float kd_omega_rp;

  /* State */
  float i_error_x;
  float i_error_y;
  float i_error_z;

  float prev_omega_roll;
  float prev_omega_pitch;
  float prev_setpoint_omega_roll;
  float prev_setpoint_omega_pitch;

  float i_error_m_x;
  float i_error_m_y;
  float i_error_m_z;

  /* Logged */
  struct vec z_axis_desired;

  float cmd_thrust;
  float cmd_roll;
  float cmd_pitch;
  float cmd_yaw;
  float r_roll;
  float r_pitch;
  float r_yaw;
  float accelz;
} controllerMellinger_t;

void controllerMellingerInit(controllerMellinger_t *self);
bool controllerMellingerTest(controllerMellinger_t *self);
void controllerMellinger(controllerMellinger_t *self, control_t *control,
                         const setpoint_t *setpoint, const sensorData_t *sensors,
                         const state_t *state, const stabilizerStep_t stabilizerStep);

void controllerMellingerFirmwareInit(void);
bool controllerMellingerFirmwareTest(void);
void controllerMellingerFirmware(control_t *control, const setpoint_t *setpoint,
                                 const sensorData_t *sensors, const state_t *state,
                                 const stabilizerStep_t stabilizerStep);

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_MELLINGER_H__ */
