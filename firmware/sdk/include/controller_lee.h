/* The built-in Lee controller, callable from an app (controller_lee.h). The `Firmware` entry
 * points drive the drone's own instance (params `ctrlLee.*`); the real header's variants
 * over a caller-owned controllerLee_t are not provided. Force-torque output. */
#ifndef __CONTROLLER_LEE_H__
#define __CONTROLLER_LEE_H__

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

void controllerLeeFirmwareInit(void);
bool controllerLeeFirmwareTest(void);
void controllerLeeFirmware(control_t *control, const setpoint_t *setpoint,
                           const sensorData_t *sensors, const state_t *state, const uint32_t tick);

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_LEE_H__ */
