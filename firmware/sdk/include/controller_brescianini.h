/* The built-in Brescianini controller, callable from an app (controller_brescianini.h): the
 * drone's own instance (params `ctrlAtt.*`). Force-torque output. */
#ifndef __CONTROLLER_BRESCIANINI_H__
#define __CONTROLLER_BRESCIANINI_H__

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

void controllerBrescianiniInit(void);
bool controllerBrescianiniTest(void);
void controllerBrescianini(control_t *control, const setpoint_t *setpoint,
                           const sensorData_t *sensors, const state_t *state,
                           const stabilizerStep_t stabilizerStep);

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_BRESCIANINI_H__ */
