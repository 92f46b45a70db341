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
SemaphoreHandle_t xSemaphoreCreateRecursiveMutex(void);
SemaphoreHandle_t xSemaphoreCreateBinaryStatic(StaticSemaphore_t *pxSemaphoreBuffer);
SemaphoreHandle_t xSemaphoreCreateMutexStatic(StaticSemaphore_t *pxMutexBuffer);
SemaphoreHandle_t xSemaphoreCreateRecursiveMutexStatic(StaticSemaphore_t *pxMutexBuffer);
SemaphoreHandle_t xSemaphoreCreateCountingStatic(const UBaseType_t uxMaxCount,
                                                 const UBaseType_t uxInitialCount,
                                                 StaticSemaphore_t *pxSemaphoreBuffer);
BaseType_t xSemaphoreTake(SemaphoreHandle_t xSemaphore, TickType_t xBlockTime);
/* A recursive mutex: its holder may take it again; it is free once given as often. */
BaseType_t xSemaphoreTakeRecursive(SemaphoreHandle_t xMutex, TickType_t xBlockTime);
BaseType_t xSemaphoreGiveRecursive(SemaphoreHandle_t xMutex);
BaseType_t xSemaphoreGive(SemaphoreHandle_t xSemaphore);
BaseType_t xSemaphoreGiveFromISR(SemaphoreHandle_t xSemaphore,
                                 BaseType_t *const pxHigherPriorityTaskWoken);
UBaseType_t uxSemaphoreGetCount(SemaphoreHandle_t xSemaphore);
void vSemaphoreDelete(SemaphoreHandle_t xSemaphore);

CRAZYSIM_EXTERN_C_END

#ifdef CRAZYSIM_FIRMWARE
#include "crazysim_fw_semphr.h" /* the kernel API the firmware uses beyond apps */
#endif

#endif /* SEMAPHORE_H */
