/* Test app: its globals are per drone. appMain counts its wake-ups every 10 ms; the param
 * `counter.step` (set per drone) is added each time; the callback counts writes. */
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "log.h"
#include "param.h"
#include "task.h"

static uint32_t total = 0, wakeups = 0, callbacks = 0, lastTick = 0;
static uint8_t step = 1;

static void stepChanged(void) { callbacks++; }

void appMain() {
  while (1) {
    vTaskDelay(M2T(10));
    wakeups++;
    total += step;
    lastTick = xTaskGetTickCount();
  }
}

PARAM_GROUP_START(counter)
PARAM_ADD_WITH_CALLBACK(PARAM_UINT8, step, &step, &stepChanged)
PARAM_GROUP_STOP(counter)

LOG_GROUP_START(counter)
LOG_ADD(LOG_UINT32, total, &total)
LOG_ADD(LOG_UINT32, wakeups, &wakeups)
LOG_ADD(LOG_UINT32, callbacks, &callbacks)
LOG_ADD(LOG_UINT32, lastTick, &lastTick)
LOG_GROUP_STOP(counter)
