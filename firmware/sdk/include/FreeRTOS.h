/* The FreeRTOS kernel's types and tick conversions, as the Crazyflie configures them: one
 * tick per millisecond of simulated time. */
#ifndef INC_FREERTOS_H
#define INC_FREERTOS_H

#include <stddef.h>
#include <stdint.h>

#include "crazysim_sdk.h"

typedef uint32_t TickType_t;
typedef TickType_t portTickType;
typedef long BaseType_t;
typedef unsigned long UBaseType_t;
typedef uint32_t StackType_t;

#define portMAX_DELAY ((TickType_t)0xffffffffUL)
#define pdFALSE ((BaseType_t)0)
#define pdTRUE ((BaseType_t)1)
#define pdPASS (pdTRUE)
#define pdFAIL (pdFALSE)
#define errQUEUE_EMPTY ((BaseType_t)0)
#define errQUEUE_FULL ((BaseType_t)0)

#ifdef CRAZYSIM_FIRMWARE
/* Building a crazyflie-firmware checkout (crazysim firmware build): its own
 * FreeRTOSConfig.h gives the tick rate, the priorities, M2T..T2S and configASSERT, and the
 * platform layer (firmware/sdk/platform/include) the kernel API beyond the apps' part. */
#include "FreeRTOSConfig.h"
#else
#define configTICK_RATE_HZ ((TickType_t)1000)
#define configMINIMAL_STACK_SIZE ((unsigned short)150)

/* ms <-> ticks (1:1), a frequency to its period in ticks, s <-> ticks. */
#define M2T(X) ((unsigned int)(X))
#define F2T(X) ((unsigned int)((configTICK_RATE_HZ / (X))))
#define T2M(X) ((unsigned int)(X))
#define S2T(X) ((portTickType)((X)*configTICK_RATE_HZ))
#define T2S(X) ((X) / (float)configTICK_RATE_HZ)

#define configASSERT(x) ((void)0)
#endif

#define portTICK_PERIOD_MS ((TickType_t)1000 / configTICK_RATE_HZ)
#define portTICK_RATE_MS portTICK_PERIOD_MS
#define pdMS_TO_TICKS(xTimeInMs) \
  ((TickType_t)(((TickType_t)(xTimeInMs) * (TickType_t)configTICK_RATE_HZ) / (TickType_t)1000U))

/* The buffers of the static-allocation forms (xTaskCreateStatic, xQueueCreateStatic...):
 * the simulation keeps its own objects, so an app's buffer is only its address. */
typedef struct {
  void *crazysim_reserved[4];
} StaticTask_t;
typedef struct {
  void *crazysim_reserved[4];
} StaticQueue_t;
typedef StaticQueue_t StaticSemaphore_t;
typedef struct {
  void *crazysim_reserved[4];
} StaticTimer_t;
typedef struct {
  void *crazysim_reserved[4];
} StaticEventGroup_t;

#ifdef CRAZYSIM_FIRMWARE
#include "crazysim_fw_freertos.h"
#endif

#endif /* INC_FREERTOS_H */
