/* The simulation platform layer for a crazyflie-firmware checkout built by crazysim
 * (`crazysim firmware build`): the FreeRTOS port and kernel names the firmware uses
 * beyond the apps' part of the SDK. Included by the SDK's FreeRTOS.h when
 * CRAZYSIM_FIRMWARE is defined; written for crazysim (no FreeRTOS code). The kernel runs
 * on simulated time, one task at a time, so critical sections and interrupt masking have
 * nothing to guard: they are no-ops. The functions are declared here; their simulated
 * implementation is the next step (docs/firmware-in-the-loop.md, "Status"). */
#ifndef CRAZYSIM_FW_FREERTOS_H
#define CRAZYSIM_FW_FREERTOS_H

#include <stddef.h>
#include <stdint.h>

/* The port (portmacro.h of ARM_CM4F): types and the scheduler's hooks. */
#define portCHAR char
#define portFLOAT float
#define portDOUBLE double
#define portLONG long
#define portSHORT short
#define portSTACK_TYPE uint32_t
#define portBASE_TYPE long
#define portBYTE_ALIGNMENT 8
#define portSTACK_GROWTH (-1)
#define portNUM_CONFIGURABLE_REGIONS 1

#ifndef configSTACK_DEPTH_TYPE
#define configSTACK_DEPTH_TYPE uint16_t
#endif
#ifndef configUSE_TRACE_FACILITY
#define configUSE_TRACE_FACILITY 1
#endif
#ifndef configGENERATE_RUN_TIME_STATS
#define configGENERATE_RUN_TIME_STATS 0
#endif

/* Nothing preempts a simulated task: yielding asks the scheduler for the next tick, and
 * interrupts are events of the simulation, never concurrent with a task. */
void crazysim_fw_yield(void);
#define portYIELD() crazysim_fw_yield()
#define portYIELD_FROM_ISR(x) ((void)(x))
#define portEND_SWITCHING_ISR(x) ((void)(x))
#define portDISABLE_INTERRUPTS() ((void)0)
#define portENABLE_INTERRUPTS() ((void)0)
#define portENTER_CRITICAL() ((void)0)
#define portEXIT_CRITICAL() ((void)0)
#define portSET_INTERRUPT_MASK_FROM_ISR() 0
#define portCLEAR_INTERRUPT_MASK_FROM_ISR(x) ((void)(x))
#define portNOP() ((void)0)
#define portINLINE __inline
#define portFORCE_INLINE inline __attribute__((always_inline))
#define portMEMORY_BARRIER() __asm volatile("" ::: "memory")
#define portTASK_FUNCTION_PROTO(vFunction, pvParameters) void vFunction(void *pvParameters)
#define portTASK_FUNCTION(vFunction, pvParameters) void vFunction(void *pvParameters)

/* Heap (heap_4's interface): each drone's allocations, counted against configTOTAL_HEAP_SIZE. */
void *pvPortMalloc(size_t xSize);
void vPortFree(void *pv);
size_t xPortGetFreeHeapSize(void);
size_t xPortGetMinimumEverFreeHeapSize(void);

/* The names FreeRTOSConfig.h maps the port's handlers to (xPortSysTickHandler...) are only
 * names here: nothing calls them. */

#endif /* CRAZYSIM_FW_FREERTOS_H */
