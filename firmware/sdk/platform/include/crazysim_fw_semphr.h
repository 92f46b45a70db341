/* Semaphores: what the firmware uses beyond the apps' semphr.h. */
#ifndef CRAZYSIM_FW_SEMPHR_H
#define CRAZYSIM_FW_SEMPHR_H

#include "task.h"

BaseType_t xSemaphoreTakeFromISR(SemaphoreHandle_t xSemaphore,
                                 BaseType_t *pxHigherPriorityTaskWoken);
TaskHandle_t xSemaphoreGetMutexHolder(SemaphoreHandle_t xMutex);
/* The old macro form: creates a binary semaphore that starts given. */
#define vSemaphoreCreateBinary(xSemaphore)                \
  do {                                                    \
    (xSemaphore) = xSemaphoreCreateBinary();              \
    if ((xSemaphore) != NULL) xSemaphoreGive(xSemaphore); \
  } while (0)

#endif /* CRAZYSIM_FW_SEMPHR_H */
