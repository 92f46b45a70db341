// Test app (C++): appMain calls std::quick_exit(3) at 0.1 s.
#include <cstdlib>

#include "FreeRTOS.h"
#include "app.h"
#include "task.h"

extern "C" void appMain() {
  vTaskDelay(M2T(100));
  std::quick_exit(3);
}
