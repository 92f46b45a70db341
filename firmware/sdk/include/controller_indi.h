/* The built-in INDI controller, callable from an app (controller_indi.h): the drone's own
 * instance (params `ctrlINDI.*`, `posCtrlIndi.*`). Its internal structs are not provided. */
#ifndef __CONTROLLER_INDI_H__
#define __CONTROLLER_INDI_H__

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

void controllerINDIInit(void);
bool controllerINDITest(void);
void controllerINDI(control_t *control, const setpoint_t *setpoint, const sensorData_t *sensors,
                    const state_t *state, const stabilizerStep_t stabilizerStep);
/* No precise landing in INDI: no-ops, as in the firmware. */
void controllerINDIEnterPreciseLand(void);
void controllerINDIExitPreciseLand(void);

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_INDI_H__ */
