/* Test app: appMain that aborts (a failed assert) at 0.2 s. */
#include <assert.h>

#include "FreeRTOS.h"
#include "app.h"
#include "task.h"

static int check(int x) { return x; }

void appMain() {
  vTaskDelay(M2T(200));
  assert(check(0) == 1);
}
