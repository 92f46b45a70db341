/* Tasks (FreeRTOS task.h, the part apps use). A drone's tasks run on simulated time:
 * vTaskDelay returns after that many 1 ms ticks of the simulation, deterministically. */
#ifndef INC_TASK_H
#define INC_TASK_H

#include "FreeRTOS.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef void *TaskHandle_t;
typedef TaskHandle_t xTaskHandle;
typedef void (*TaskFunction_t)(void *);

#define tskIDLE_PRIORITY ((UBaseType_t)0U)

/* Ticks (ms) since the drone booted. */
TickType_t xTaskGetTickCount(void);
TickType_t xTaskGetTickCountFromISR(void);
void vTaskDelay(const TickType_t xTicksToDelay);
/* Wakes at *pxPreviousWakeTime + xTimeIncrement and advances *pxPreviousWakeTime. */
void vTaskDelayUntil(TickType_t *const pxPreviousWakeTime, const TickType_t xTimeIncrement);
BaseType_t xTaskDelayUntil(TickType_t *const pxPreviousWakeTime, const TickType_t xTimeIncrement);
/* Gives the other tasks of the drone their turn: resumes on the next tick. */
void vTaskYield(void);
#define taskYIELD() vTaskYield()

/* A further task of the drone, started on the next tick (priority and stack depth are
 * accepted and not used: every task has its own 256 KiB stack). */
BaseType_t xTaskCreate(TaskFunction_t pxTaskCode, const char *const pcName,
                       const uint32_t usStackDepth, void *const pvParameters,
                       UBaseType_t uxPriority, TaskHandle_t *const pxCreatedTask);
/* vTaskDelete(NULL) ends the calling task. */
void vTaskDelete(TaskHandle_t xTaskToDelete);

#define taskENTER_CRITICAL() ((void)0)
#define taskEXIT_CRITICAL() ((void)0)

CRAZYSIM_EXTERN_C_END

#endif /* INC_TASK_H */
