/* The built-in PID controller, callable from an app (controller_pid.h). It is the drone's
 * own PID instance: its gains are the `pid_rate`, `pid_attitude`, `posCtlPid` and
 * `velCtlPid` params, its logs `controller.*`. */
#ifndef __CONTROLLER_PID_H__
#define __CONTROLLER_PID_H__

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

void controllerPidInit(void);
bool controllerPidTest(void);
void controllerPid(control_t *control, const setpoint_t *setpoint, const sensorData_t *sensors,
                   const state_t *state, const stabilizerStep_t stabilizerStep);

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_PID_H__ */
