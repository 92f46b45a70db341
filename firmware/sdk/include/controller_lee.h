/* The built-in Lee controller, callable from an app (controller_lee.h). The `Firmware` entry
 * points drive the drone's own instance (params `ctrlLee.*`). The variants over a
 * caller-owned controllerLee_t run the same controller on the caller's struct:
 * controllerLeeInit copies the drone's instance (its gains) and clears the integrators.
 * Force-torque output. */
#ifndef __CONTROLLER_LEE_H__
#define __CONTROLLER_LEE_H__

#include "math3d.h"
#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef struct controllerLee_s {
  float mass;     /* kg */
  float thrustSi; /* N */
  struct vec J;   /* the inertia's diagonal, kg m^2 */

  /* Position PID */
  struct vec Kpos_P;
  float Kpos_P_limit;
  struct vec Kpos_D;
  float Kpos_D_limit;
  struct vec Kpos_I;
  float Kpos_I_limit;
  struct vec i_error_pos;
  struct vec p_error;
  struct vec v_error;
  /* Attitude PID */
  struct vec KR;
  struct vec Komega;
  struct vec KI;
  struct vec i_error_att;
  /* Logged */
  struct vec rpy;
  struct vec rpy_des;
  struct mat33 R_des;
  struct vec omega;
  struct vec omega_r;
  struct vec u;
} controllerLee_t;

void controllerLeeInit(controllerLee_t *self);
void controllerLeeReset(controllerLee_t *self);
void controllerLee(controllerLee_t *self, control_t *control, const setpoint_t *setpoint,
                   const sensorData_t *sensors, const state_t *state, const uint32_t tick);

void controllerLeeFirmwareInit(void);
bool controllerLeeFirmwareTest(void);
void controllerLeeFirmware(control_t *control, const setpoint_t *setpoint,
                           const sensorData_t *sensors, const state_t *state, const uint32_t tick);

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_LEE_H__ */
