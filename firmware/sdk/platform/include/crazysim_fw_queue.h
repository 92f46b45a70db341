/* Queues: what the firmware uses beyond the apps' queue.h (crazysim_fw_freertos.h says why
 * these are only declared). */
#ifndef CRAZYSIM_FW_QUEUE_H
#define CRAZYSIM_FW_QUEUE_H

#include "task.h"

typedef void *QueueSetHandle_t;
typedef void *QueueSetMemberHandle_t;

BaseType_t xQueueSendToBackFromISR(QueueHandle_t xQueue, const void *const pvItemToQueue,
                                   BaseType_t *const pxHigherPriorityTaskWoken);
BaseType_t xQueueSendToFrontFromISR(QueueHandle_t xQueue, const void *const pvItemToQueue,
                                    BaseType_t *const pxHigherPriorityTaskWoken);
BaseType_t xQueueOverwriteFromISR(QueueHandle_t xQueue, const void *const pvItemToQueue,
                                  BaseType_t *const pxHigherPriorityTaskWoken);
BaseType_t xQueuePeekFromISR(QueueHandle_t xQueue, void *const pvBuffer);
BaseType_t xQueueIsQueueEmptyFromISR(const QueueHandle_t xQueue);
BaseType_t xQueueIsQueueFullFromISR(const QueueHandle_t xQueue);
UBaseType_t uxQueueMessagesWaitingFromISR(const QueueHandle_t xQueue);
/* The queue registry and the trace facility's numbers (queuemonitor.c). */
void vQueueAddToRegistry(QueueHandle_t xQueue, const char *pcQueueName);
void vQueueUnregisterQueue(QueueHandle_t xQueue);
const char *pcQueueGetName(QueueHandle_t xQueue);
void vQueueSetQueueNumber(QueueHandle_t xQueue, UBaseType_t uxQueueNumber);
UBaseType_t uxQueueGetQueueNumber(QueueHandle_t xQueue);

#endif /* CRAZYSIM_FW_QUEUE_H */
