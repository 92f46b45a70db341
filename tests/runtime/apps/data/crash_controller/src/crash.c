/* Test app: an out-of-tree controller that dereferences a null pointer after 0.5 s. */
#include <stddef.h>

#include "controller.h"

static volatile int* nowhere = NULL;

void controllerOutOfTreeInit(void) {}
bool controllerOutOfTreeTest(void) { return true; }

void controllerOutOfTree(control_t* control, const setpoint_t* setpoint,
                         const sensorData_t* sensors, const state_t* state,
                         const stabilizerStep_t tick) {
  control->controlMode = controlModeLegacy;
  control->thrust = 0;
  if (tick > 500) *nowhere = 42; /* the line the error names */
}
