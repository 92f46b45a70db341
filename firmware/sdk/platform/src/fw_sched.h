/* The simulated FreeRTOS scheduler of a linked checkout (fw_sched.c): the platform's own
 * interface between the scheduler and the kernel objects (fw_kernel.c) and the simulated
 * hardware. One module is loaded per drone, so all of this is per drone. */
#ifndef CRAZYSIM_FW_SCHED_H
#define CRAZYSIM_FW_SCHED_H

#include <stdint.h>

#include "FreeRTOS.h"
#include "task.h"

/* What the scheduler does on simulated time:
 * - tasks are coroutines, each on its own stack (mmap'd, a guard page below); the
 *   highest-priority ready task runs, FIFO among equal priorities, until it blocks, yields
 *   or is preempted by a task it made ready (a give, a send, a notify of a higher
 *   priority switches at once, as FreeRTOS's preemption does);
 * - running code takes no simulated time: the tick advances only between runs, when every
 *   task is blocked (crazysim_fw_sched_tick);
 * - "interrupts" are the host's calls between runs (the FromISR forms), never concurrent
 *   with a task. */

/* A task blocks on `object` (any address naming what it waits for; NULL for a pure delay)
 * for at most `ticks` (portMAX_DELAY: no timeout; 0: does not block). Returns 1 when
 * crazysim_fw_sched_wake(object) woke it, 0 on a timeout. Outside a task (the host, an
 * "interrupt") it returns 0 at once. */
int crazysim_fw_sched_block(const void *object, TickType_t ticks);

/* Makes every task blocked on `object` ready. From a task, switches to a woken task of a
 * higher priority at once (preemption); from the host, the next run picks it. */
void crazysim_fw_sched_wake(const void *object);

/* Is the caller a task (not the host, not an interrupt)? */
int crazysim_fw_sched_in_task(void);

/* The remaining ticks of a wait that started at `start` for `ticks` (portMAX_DELAY stays
 * portMAX_DELAY), for a retry after a wake-up that another task beat to the object. */
TickType_t crazysim_fw_sched_remaining(TickType_t start, TickType_t ticks);

/* Host side: advances the tick by one (wakes timed-out tasks and due timers), runs every
 * ready task until all are blocked. */
void crazysim_fw_sched_tick(void);
void crazysim_fw_sched_run(void);

/* The software timers' service (fw_kernel.c): the earliest expiry of an active timer, or
 * 0 with *any = 0; runs the callbacks of every timer due at `now`. */
TickType_t crazysim_fw_timers_next(int *any);
void crazysim_fw_timers_run(TickType_t now);
/* The timers changed (start, stop, period): the service task re-reads its next expiry. */
void crazysim_fw_timers_changed(void);

/* Stops the drone's firmware: the reason is kept for crazysim_fw_fault_text() and SIGABRT
 * is raised on the calling thread (the host's guard catches it and ends this drone's
 * flight). Never returns. */
__attribute__((noreturn)) void crazysim_fw_stop(const char *kind, const char *detail);

/* The text crazysim_fw_stop kept ("" when the firmware did not stop); a text set directly
 * (a refusal at boot that raises nothing). */
const char *crazysim_fw_fault(void);
void crazysim_fw_set_fault(const char *text);

/* The task that owns the guard page at `address`, or NULL (stack overflow reporting). */
const char *crazysim_fw_sched_stack_owner(uintptr_t address);

#endif /* CRAZYSIM_FW_SCHED_H */
