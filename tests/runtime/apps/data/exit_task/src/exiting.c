/* Test app: a task that calls exit(0) at 0.3 s, as a C program ends when it is done. */
#include <stdlib.h>

#include "FreeRTOS.h"
#include "app.h"
#include "task.h"

static void finisher(void *arg) {
  (void)arg;
  vTaskDelay(M2T(300));
  exit(0);
}

void appMain() {
  xTaskCreate(finisher, "finisher", 300, NULL, 1, NULL);
  for (;;) vTaskDelay(M2T(100));
}
