/* crazysim example app: a persistent param, as the firmware's app_persistent_param. The app
 * counts its boots in `persist.boots` (PARAM_PERSISTENT: loaded from the drone's storage
 * when the app starts) and stores the new count; a drone rebooted on the same storage
 * counts on from there. */
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "param.h"
#include "task.h"

#define DEBUG_MODULE "PERSIST"
#include "debug.h"

static uint16_t boots = 0;
static uint8_t stored = 0;

void appMain() {
  vTaskDelay(M2T(100));
  const paramVarId_t id = paramGetVarId("persist", "boots");
  paramSetInt(id, paramGetInt(id) + 1);
  stored = paramPersistentStoreByVarId(id) ? 1 : 0;
  DEBUG_PRINT("boot %d, %s\n", paramGetInt(id), stored ? "stored" : "not stored");
}

PARAM_GROUP_START(persist)
PARAM_ADD(PARAM_UINT16 | PARAM_PERSISTENT, boots, &boots)
PARAM_ADD(PARAM_UINT8 | PARAM_RONLY, stored, &stored)
PARAM_GROUP_STOP(persist)
