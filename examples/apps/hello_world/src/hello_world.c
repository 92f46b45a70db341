/* crazysim example app: greets on the console every 2 s of simulated time, as the
 * firmware's app_hello_world does, and counts its greetings in a log variable. */
#include <stdbool.h>
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "log.h"
#include "task.h"

#define DEBUG_MODULE "HELLOWORLD"
#include "debug.h"

static uint32_t greetings = 0;

void appMain() {
  DEBUG_PRINT("Waiting for activation ...\n");
  while (1) {
    vTaskDelay(M2T(2000));
    greetings++;
    DEBUG_PRINT("Hello World! (%u at %u ms)\n", (unsigned)greetings,
                (unsigned)T2M(xTaskGetTickCount()));
  }
}

LOG_GROUP_START(hello)
LOG_ADD(LOG_UINT32, greetings, &greetings)
LOG_GROUP_STOP(hello)
