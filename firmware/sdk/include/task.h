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
/* The stack buffer is not used: every task runs on a stack of its own (256 KiB). */
TaskHandle_t xTaskCreateStatic(TaskFunction_t pxTaskCode, const char *const pcName,
                               const uint32_t ulStackDepth, void *const pvParameters,
                               UBaseType_t uxPriority, StackType_t *const puxStackBuffer,
                               StaticTask_t *const pxTaskBuffer);
/* NULL or the calling task's handle ends the calling task; another task is not ended. */
void vTaskDelete(TaskHandle_t xTaskToDelete);
TaskHandle_t xTaskGetCurrentTaskHandle(void);
char *pcTaskGetName(TaskHandle_t xTaskToQuery);
/* Words (StackType_t) of the task's stack it has never used: of its own 256 KiB stack, not
 * of the depth it was created with, in whole KiB (256 words). */
UBaseType_t uxTaskGetStackHighWaterMark(TaskHandle_t xTask);

#define taskENTER_CRITICAL() ((void)0)
#define taskEXIT_CRITICAL() ((void)0)

CRAZYSIM_EXTERN_C_END

#ifdef CRAZYSIM_FIRMWARE
#include "crazysim_fw_task.h" /* the kernel API the firmware uses beyond apps */
#endif

#endif /* INC_TASK_H */
