/* The Crazyflie firmware's static allocation macros (static_mem.h), so that an app written
 * with them builds unchanged. They declare the buffers FreeRTOS's static forms take; the
 * simulation gives every task its own stack and every queue its own storage regardless. */
#ifndef STATIC_MEM_H_
#define STATIC_MEM_H_

#include <stdint.h>

#include "FreeRTOS.h"
#include "queue.h"
#include "task.h"

/* The real firmware places these in the STM32's core-coupled memory; the host has none. */
#define NO_DMA_CCM_SAFE_ZERO_INIT
#define FORCE_CCM_ZERO_INIT

#define STATIC_MEM_TASK_ALLOC(NAME, STACK_DEPTH)                  \
  static const uint32_t osSys_##NAME##StackDepth = (STACK_DEPTH); \
  static StackType_t osSys_##NAME##StackBuffer[1];                \
  static StaticTask_t osSys_##NAME##TaskBuffer
#define STATIC_MEM_TASK_ALLOC_STACK_NO_DMA_CCM_SAFE(NAME, STACK_DEPTH) \
  STATIC_MEM_TASK_ALLOC(NAME, STACK_DEPTH)
#define STATIC_MEM_TASK_CREATE(NAME, FUNCTION, TASK_NAME, PARAMETERS, PRIORITY)                  \
  xTaskCreateStatic((FUNCTION), (TASK_NAME), osSys_##NAME##StackDepth, (PARAMETERS), (PRIORITY), \
                    osSys_##NAME##StackBuffer, &osSys_##NAME##TaskBuffer)

#define STATIC_MEM_QUEUE_ALLOC(NAME, LENGTH, ITEM_SIZE)          \
  static const UBaseType_t osSys_##NAME##Length = (LENGTH);      \
  static const UBaseType_t osSys_##NAME##ItemSize = (ITEM_SIZE); \
  static StaticQueue_t osSys_##NAME##Mgm
#define STATIC_MEM_QUEUE_CREATE(NAME) \
  xQueueCreateStatic(osSys_##NAME##Length, osSys_##NAME##ItemSize, NULL, &osSys_##NAME##Mgm)

#endif /* STATIC_MEM_H_ */
