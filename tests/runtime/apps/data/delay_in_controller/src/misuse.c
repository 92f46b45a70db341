/* Test app: calls vTaskDelay from the controller (the stabilizer task must never block). */
#include "FreeRTOS.h"
#include "controller.h"
#include "task.h"

void controllerOutOfTreeInit(void) {}
bool controllerOutOfTreeTest(void) { return true; }
void controllerOutOfTree(control_t* control, const setpoint_t* setpoint,
                         const sensorData_t* sensors, const state_t* state,
                         const stabilizerStep_t tick) {
  control->thrust = 0;
  if (tick == 100) vTaskDelay(10);
}
