/* Software timers: what the firmware uses beyond the apps' timers.h. */
#ifndef CRAZYSIM_FW_TIMERS_H
#define CRAZYSIM_FW_TIMERS_H

typedef void (*PendedFunction_t)(void *, uint32_t);
BaseType_t xTimerPendFunctionCall(PendedFunction_t xFunctionToPend, void *pvParameter1,
                                  uint32_t ulParameter2, TickType_t xTicksToWait);
BaseType_t xTimerPendFunctionCallFromISR(PendedFunction_t xFunctionToPend, void *pvParameter1,
                                         uint32_t ulParameter2,
                                         BaseType_t *pxHigherPriorityTaskWoken);
TaskHandle_t xTimerGetTimerDaemonTaskHandle(void);

#endif /* CRAZYSIM_FW_TIMERS_H */
