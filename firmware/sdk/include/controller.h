/* The controller table and the out-of-tree controller's entry points (controller.h).
 * `stabilizer.controller` takes these values; an app built with CONFIG_CONTROLLER_OOT=y
 * boots on its controller, and `stabilizer.controller = 6` selects it at run time. */
#ifndef __CONTROLLER_H__
#define __CONTROLLER_H__

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef enum {
  ControllerTypeAutoSelect,
  ControllerTypePID,
  ControllerTypeMellinger,
  ControllerTypeINDI,
  ControllerTypeBrescianini,
  ControllerTypeLee,
#ifdef CONFIG_CONTROLLER_OOT
  ControllerTypeOot,
#endif
  ControllerType_COUNT,
} ControllerType;

/* The drone's active controller (the one `stabilizer.controller` chose). */
void controllerInit(ControllerType controller);
bool controllerTest(void);
void controller(control_t *control, const setpoint_t *setpoint, const sensorData_t *sensors,
                const state_t *state, const stabilizerStep_t stabilizerStep);
ControllerType controllerGetType(void);
const char *controllerGetName(void);

#ifdef CONFIG_CONTROLLER_OOT
/* Written by the app. */
void controllerOutOfTreeInit(void);
bool controllerOutOfTreeTest(void);
void controllerOutOfTree(control_t *control, const setpoint_t *setpoint,
                         const sensorData_t *sensors, const state_t *state,
                         const stabilizerStep_t stabilizerStep);
#endif

CRAZYSIM_EXTERN_C_END

#endif /* __CONTROLLER_H__ */
