/* Queues (FreeRTOS queue.h, the part apps use). A drone's tasks run cooperatively on
 * simulated time: a task that must wait for room or for an item sleeps a tick at a time
 * until it gets it or its wait (in ticks, portMAX_DELAY for ever) runs out. A task woken by
 * another task's send resumes on the next tick, not at once as under preemption. Waiting
 * is only possible in a task: from a controller a call that would wait returns at once. */
#ifndef INC_QUEUE_H
#define INC_QUEUE_H

#include "FreeRTOS.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef void *QueueHandle_t;
typedef QueueHandle_t xQueueHandle;

/* NULL when the length is 0. Freed with the app, or by vQueueDelete. */
QueueHandle_t xQueueCreate(const UBaseType_t uxQueueLength, const UBaseType_t uxItemSize);
/* The storage and queue buffers are not used: the queue keeps its own. */
QueueHandle_t xQueueCreateStatic(const UBaseType_t uxQueueLength, const UBaseType_t uxItemSize,
                                 uint8_t *pucQueueStorageBuffer, StaticQueue_t *pxQueueBuffer);
void vQueueDelete(QueueHandle_t xQueue);

BaseType_t xQueueSend(QueueHandle_t xQueue, const void *const pvItemToQueue,
                      TickType_t xTicksToWait);
BaseType_t xQueueSendToBack(QueueHandle_t xQueue, const void *const pvItemToQueue,
                            TickType_t xTicksToWait);
BaseType_t xQueueSendToFront(QueueHandle_t xQueue, const void *const pvItemToQueue,
                             TickType_t xTicksToWait);
/* For a queue of length 1: writes the item whether or not the queue is full. */
BaseType_t xQueueOverwrite(QueueHandle_t xQueue, const void *const pvItemToQueue);
BaseType_t xQueueReceive(QueueHandle_t xQueue, void *const pvBuffer, TickType_t xTicksToWait);
BaseType_t xQueuePeek(QueueHandle_t xQueue, void *const pvBuffer, TickType_t xTicksToWait);
UBaseType_t uxQueueMessagesWaiting(const QueueHandle_t xQueue);
UBaseType_t uxQueueSpacesAvailable(const QueueHandle_t xQueue);
BaseType_t xQueueReset(QueueHandle_t xQueue);

/* There are no interrupts in a simulated drone: the FromISR forms never wait and never
 * wake a higher-priority task. */
BaseType_t xQueueSendFromISR(QueueHandle_t xQueue, const void *const pvItemToQueue,
                             BaseType_t *const pxHigherPriorityTaskWoken);
BaseType_t xQueueReceiveFromISR(QueueHandle_t xQueue, void *const pvBuffer,
                                BaseType_t *const pxHigherPriorityTaskWoken);

CRAZYSIM_EXTERN_C_END

#ifdef CRAZYSIM_FIRMWARE
#include "crazysim_fw_queue.h" /* the kernel API the firmware uses beyond apps */
#endif

#endif /* INC_QUEUE_H */
