/* Test app: appMain that never yields after 0.1 s. */
#include "FreeRTOS.h"
#include "app.h"
#include "task.h"

volatile unsigned long spins = 0;

void appMain() {
  vTaskDelay(M2T(100));
  while (1) spins++;
}
