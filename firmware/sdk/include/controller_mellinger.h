/* The built-in Mellinger controller, callable from an app (controller_mellinger.h). The
 * `Firmware` entry points drive the drone's own instance (params `ctrlMel.*`). The real
 * header's variants over a caller-owned controllerMellinger_t are not provided. */
#ifndef __CONTROLLER_MELLINGER_H__
#define __CONTROLLER_MELLINGER_H__

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

void controllerMellingerFirmwareInit(void);
bool controllerMellingerFirmwareTest(void);
void controllerMellingerFirmware(control_t *control, const setpoint_t *setpoint,
                                 const sensorData_t *sensors, const state_t *state,
                                 const stabilizerStep_t stabilizerStep);

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_MELLINGER_H__ */
