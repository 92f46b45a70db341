/* Test app: an out-of-tree controller that hands every call to the built-in controller
 * `wrap.which` names (1 PID, 2 Mellinger, 3 INDI, 4 Brescianini, 5 Lee) through the SDK's
 * C entry points, and counts the calls. */
#include <stdint.h>

#include "controller.h"
#include "controller_brescianini.h"
#include "controller_indi.h"
#include "controller_lee.h"
#include "controller_mellinger.h"
#include "controller_pid.h"
#include "log.h"
#include "param.h"

static uint8_t which = 1;
static uint8_t initialised = 0;
static uint32_t calls = 0;

static void init_which(void) {
  switch (which) {
    case 2:
      controllerMellingerFirmwareInit();
      break;
    case 3:
      controllerINDIInit();
      break;
    case 4:
      controllerBrescianiniInit();
      break;
    case 5:
      controllerLeeFirmwareInit();
      break;
    default:
      controllerPidInit();
      break;
  }
  initialised = which;
}

void controllerOutOfTreeInit(void) { init_which(); }

bool controllerOutOfTreeTest(void) { return true; }

void controllerOutOfTree(control_t *control, const setpoint_t *setpoint,
                         const sensorData_t *sensors, const state_t *state,
                         const stabilizerStep_t tick) {
  if (initialised != which) init_which();
  calls++;
  switch (which) {
    case 2:
      controllerMellingerFirmware(control, setpoint, sensors, state, tick);
      break;
    case 3:
      controllerINDI(control, setpoint, sensors, state, tick);
      break;
    case 4:
      controllerBrescianini(control, setpoint, sensors, state, tick);
      break;
    case 5:
      controllerLeeFirmware(control, setpoint, sensors, state, tick);
      break;
    default:
      controllerPid(control, setpoint, sensors, state, tick);
      break;
  }
}

PARAM_GROUP_START(wrap)
PARAM_ADD(PARAM_UINT8, which, &which)
PARAM_GROUP_STOP(wrap)

LOG_GROUP_START(wrap)
LOG_ADD(LOG_UINT32, calls, &calls)
LOG_GROUP_STOP(wrap)
