/* Semaphores and mutexes (FreeRTOS semphr.h), as queues of empty items: the same
 * cooperative waiting on simulated time as queue.h. A mutex has no priority inheritance
 * (there is no preemption to invert) and is not recursive. */
#ifndef SEMAPHORE_H
#define SEMAPHORE_H

#include "queue.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef QueueHandle_t SemaphoreHandle_t;
typedef SemaphoreHandle_t xSemaphoreHandle;

/* Binary: created empty (take blocks until a give). Mutex: created available. */
SemaphoreHandle_t xSemaphoreCreateBinary(void);
SemaphoreHandle_t xSemaphoreCreateMutex(void);
SemaphoreHandle_t xSemaphoreCreateCounting(const UBaseType_t uxMaxCount,
                                           const UBaseType_t uxInitialCount);
BaseType_t xSemaphoreTake(SemaphoreHandle_t xSemaphore, TickType_t xBlockTime);
BaseType_t xSemaphoreGive(SemaphoreHandle_t xSemaphore);
BaseType_t xSemaphoreGiveFromISR(SemaphoreHandle_t xSemaphore,
                                 BaseType_t *const pxHigherPriorityTaskWoken);
UBaseType_t uxSemaphoreGetCount(SemaphoreHandle_t xSemaphore);
void vSemaphoreDelete(SemaphoreHandle_t xSemaphore);

CRAZYSIM_EXTERN_C_END

#endif /* SEMAPHORE_H */
