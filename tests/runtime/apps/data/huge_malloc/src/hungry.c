/* Test app: appMain asks for 1 TiB at 0.2 s and writes to it without checking. */
#include <stdlib.h>
#include <string.h>

#include "FreeRTOS.h"
#include "app.h"
#include "task.h"

void appMain() {
  vTaskDelay(M2T(200));
  volatile size_t size = (size_t)1 << 40;
  char *volatile p = malloc(size);
  p[0] = 1;
  for (;;) vTaskDelay(M2T(100));
}
