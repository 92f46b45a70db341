/* The FreeRTOS kernel objects of a linked checkout (crazysim firmware build's module): the
 * heap (glibc's allocator, counted against configTOTAL_HEAP_SIZE), queues, semaphores and
 * mutexes as item buffers, event groups and software timers, all on the simulated
 * scheduler of fw_sched.c: a wait that cannot be satisfied at once blocks the task until
 * the object changes or its ticks run out; a timer's callback runs in the timer service
 * task when its tick comes. Written for crazysim from FreeRTOS's documented behaviour.
 * One module is loaded per drone (RTLD_LOCAL), so this file's statics are per drone. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "FreeRTOS.h"
#include "crazysim_fw_platform.h"
#include "event_groups.h"
#include "fw_sched.h"
#include "queue.h"
#include "semphr.h"
#include "task.h"
#include "timers.h"

/* The checkout links its own abort() (src/utils/src/abort.c: a loop, for the ARM's
 * -nostdlib link) and malloc()/free() (src/utils/src/malloc.c: the FreeRTOS heap), and the
 * module binds its own names first (-Bsymbolic). So the platform stops with SIGABRT by
 * raise(), and its heap takes memory from glibc's allocator by its internal names: calling
 * malloc here would be the firmware's malloc, which calls pvPortMalloc. */
void *__libc_malloc(size_t size);
void __libc_free(void *ptr);

void crazysim_fw_not_simulated(const char *what) {
  fprintf(stderr, "crazysim platform: %s is not simulated yet\n", what);
  fflush(stderr);
  raise(SIGABRT);
  _Exit(134);
}

/* Why the firmware stopped (crazysim_fw_stop, fw_sched.h), for the host. */
static char fault_text[512];

void crazysim_fw_stop(const char *kind, const char *detail) {
  snprintf(fault_text, sizeof fault_text, "%s: %s", kind, detail);
  raise(SIGABRT);
  _Exit(134); /* not reached under the host's guard */
}

void crazysim_fw_set_fault(const char *text) {
  snprintf(fault_text, sizeof fault_text, "%s", text);
}
const char *crazysim_fw_fault(void) { return fault_text; }

/* --- the heap (heap_4's interface) -------------------------------------------------- */

typedef union {
  size_t size;
  max_align_t align;
} heap_header;

static size_t heap_used, heap_peak;

void *pvPortMalloc(size_t xSize) {
  if (xSize == 0) return NULL;
  heap_header *h = NULL;
  if (heap_used + xSize <= (size_t)configTOTAL_HEAP_SIZE)
    h = __libc_malloc(sizeof(heap_header) + xSize);
  if (h == NULL) {
#if defined(configUSE_MALLOC_FAILED_HOOK) && configUSE_MALLOC_FAILED_HOOK
    /* The firmware's hook stops the motors and hangs; the simulated drone stops (the same
     * for the flight) and says why. */
    char what[96];
    snprintf(what, sizeof what, "pvPortMalloc(%zu) failed: %zu of %zu heap bytes in use", xSize,
             heap_used, (size_t)configTOTAL_HEAP_SIZE);
    crazysim_fw_stop("firmware_malloc_failed", what);
#endif
    return NULL;
  }
  h->size = xSize;
  heap_used += xSize;
  if (heap_used > heap_peak) heap_peak = heap_used;
  return h + 1;
}

void vPortFree(void *pv) {
  if (pv == NULL) return;
  heap_header *h = (heap_header *)pv - 1;
  heap_used -= h->size;
  __libc_free(h);
}

size_t xPortGetFreeHeapSize(void) { return (size_t)configTOTAL_HEAP_SIZE - heap_used; }
size_t xPortGetMinimumEverFreeHeapSize(void) { return (size_t)configTOTAL_HEAP_SIZE - heap_peak; }

/* Kernel objects come from the FreeRTOS heap, as in FreeRTOS. */
static void *zalloc(size_t size) {
  void *p = pvPortMalloc(size);
  if (p != NULL) memset(p, 0, size);
  return p;
}

/* --- queues and semaphores ---------------------------------------------------------- */

/* A semaphore is a queue of zero-size items: count is the semaphore's count. */
typedef struct {
  UBaseType_t length, item_size, count, head;
  /* Tasks blocked on this queue, receivers and senders: a change wakes (scans the tasks)
   * only when someone waits for it, and most changes have no one waiting. */
  UBaseType_t receivers_waiting, senders_waiting;
  unsigned char *items;
  const char *name;
  UBaseType_t number;
} fw_queue;

static fw_queue *queue_new(UBaseType_t length, UBaseType_t item_size, UBaseType_t initial) {
  if (length == 0) return NULL;
  fw_queue *q = zalloc(sizeof *q);
  if (q == NULL) return NULL;
  q->length = length;
  q->item_size = item_size;
  q->count = initial;
  if (item_size > 0) {
    q->items = zalloc((size_t)length * item_size);
    if (q->items == NULL) {
      vPortFree(q);
      return NULL;
    }
  }
  return q;
}

QueueHandle_t xQueueCreate(const UBaseType_t uxQueueLength, const UBaseType_t uxItemSize) {
  return queue_new(uxQueueLength, uxItemSize, 0);
}
QueueHandle_t xQueueCreateStatic(const UBaseType_t uxQueueLength, const UBaseType_t uxItemSize,
                                 uint8_t *pucQueueStorageBuffer, StaticQueue_t *pxQueueBuffer) {
  (void)pucQueueStorageBuffer;
  (void)pxQueueBuffer;
  return queue_new(uxQueueLength, uxItemSize, 0);
}
void vQueueDelete(QueueHandle_t xQueue) {
  fw_queue *q = xQueue;
  if (q == NULL) return;
  vPortFree(q->items);
  vPortFree(q);
}

/* Waiting: a receiver blocks on &q->count ("an item came"), a sender on &q->length ("room
 * came"); every change wakes all waiters of its kind and each retries with what is left of
 * its wait (the highest priority runs first, so it gets the item first, as in FreeRTOS). */
static BaseType_t queue_put(fw_queue *q, const void *item, int front, TickType_t wait) {
  const TickType_t start = xTaskGetTickCount();
  while (q->count == q->length) {
    const TickType_t left = crazysim_fw_sched_remaining(start, wait);
    int woken = 0;
    if (left > 0) {
      q->senders_waiting++;
      woken = crazysim_fw_sched_block(&q->length, left);
      q->senders_waiting--;
    }
    if (!woken && q->count == q->length) return errQUEUE_FULL;
  }
  UBaseType_t slot;
  if (front) {
    q->head = (q->head + q->length - 1) % q->length;
    slot = q->head;
  } else {
    slot = (q->head + q->count) % q->length;
  }
  if (q->item_size > 0 && item != NULL) memcpy(q->items + slot * q->item_size, item, q->item_size);
  q->count++;
  if (q->receivers_waiting > 0) crazysim_fw_sched_wake(&q->count);
  return pdPASS;
}

static BaseType_t queue_get(fw_queue *q, void *buffer, int peek, TickType_t wait) {
  const TickType_t start = xTaskGetTickCount();
  while (q->count == 0) {
    const TickType_t left = crazysim_fw_sched_remaining(start, wait);
    int woken = 0;
    if (left > 0) {
      q->receivers_waiting++;
      woken = crazysim_fw_sched_block(&q->count, left);
      q->receivers_waiting--;
    }
    if (!woken && q->count == 0) return errQUEUE_EMPTY;
  }
  if (q->item_size > 0 && buffer != NULL)
    memcpy(buffer, q->items + q->head * q->item_size, q->item_size);
  if (!peek) {
    q->head = (q->head + 1) % q->length;
    q->count--;
    if (q->senders_waiting > 0) crazysim_fw_sched_wake(&q->length);
  } else if (q->receivers_waiting > 0) {
    crazysim_fw_sched_wake(&q->count); /* a peek leaves the item for the next waiter */
  }
  return pdPASS;
}

BaseType_t xQueueSend(QueueHandle_t xQueue, const void *const pvItemToQueue,
                      TickType_t xTicksToWait) {
  return queue_put(xQueue, pvItemToQueue, 0, xTicksToWait);
}
BaseType_t xQueueSendToBack(QueueHandle_t xQueue, const void *const pvItemToQueue,
                            TickType_t xTicksToWait) {
  return queue_put(xQueue, pvItemToQueue, 0, xTicksToWait);
}
BaseType_t xQueueSendToFront(QueueHandle_t xQueue, const void *const pvItemToQueue,
                             TickType_t xTicksToWait) {
  return queue_put(xQueue, pvItemToQueue, 1, xTicksToWait);
}
BaseType_t xQueueSendFromISR(QueueHandle_t xQueue, const void *const pvItemToQueue,
                             BaseType_t *const pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_put(xQueue, pvItemToQueue, 0, 0);
}
BaseType_t xQueueOverwrite(QueueHandle_t xQueue, const void *const pvItemToQueue) {
  fw_queue *q = xQueue;
  if (q->count == q->length) {
    q->head = 0;
    q->count = 0;
  }
  return queue_put(q, pvItemToQueue, 0, 0);
}
BaseType_t xQueueReceive(QueueHandle_t xQueue, void *const pvBuffer, TickType_t xTicksToWait) {
  return queue_get(xQueue, pvBuffer, 0, xTicksToWait);
}
BaseType_t xQueuePeek(QueueHandle_t xQueue, void *const pvBuffer, TickType_t xTicksToWait) {
  return queue_get(xQueue, pvBuffer, 1, xTicksToWait);
}
BaseType_t xQueueReceiveFromISR(QueueHandle_t xQueue, void *const pvBuffer,
                                BaseType_t *const pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_get(xQueue, pvBuffer, 0, 0);
}
UBaseType_t uxQueueMessagesWaiting(const QueueHandle_t xQueue) {
  return ((const fw_queue *)xQueue)->count;
}
UBaseType_t uxQueueSpacesAvailable(const QueueHandle_t xQueue) {
  const fw_queue *q = xQueue;
  return q->length - q->count;
}
BaseType_t xQueueReset(QueueHandle_t xQueue) {
  fw_queue *q = xQueue;
  q->head = 0;
  q->count = 0;
  if (q->senders_waiting > 0) crazysim_fw_sched_wake(&q->length);
  return pdPASS;
}
void vQueueAddToRegistry(QueueHandle_t xQueue, const char *pcQueueName) {
  ((fw_queue *)xQueue)->name = pcQueueName;
}
void vQueueUnregisterQueue(QueueHandle_t xQueue) { ((fw_queue *)xQueue)->name = NULL; }
const char *pcQueueGetName(QueueHandle_t xQueue) { return ((fw_queue *)xQueue)->name; }
void vQueueSetQueueNumber(QueueHandle_t xQueue, UBaseType_t uxQueueNumber) {
  ((fw_queue *)xQueue)->number = uxQueueNumber;
}
UBaseType_t uxQueueGetQueueNumber(QueueHandle_t xQueue) { return ((fw_queue *)xQueue)->number; }

/* Binary: empty at creation. Mutex: available at creation, no owner tracking (one task
 * runs at a time and nothing preempts it, so there is no priority to inherit). */
SemaphoreHandle_t xSemaphoreCreateBinary(void) { return queue_new(1, 0, 0); }
SemaphoreHandle_t xSemaphoreCreateMutex(void) { return queue_new(1, 0, 1); }
SemaphoreHandle_t xSemaphoreCreateMutexStatic(StaticSemaphore_t *pxMutexBuffer) {
  (void)pxMutexBuffer;
  return queue_new(1, 0, 1);
}
SemaphoreHandle_t xSemaphoreCreateBinaryStatic(StaticSemaphore_t *pxSemaphoreBuffer) {
  (void)pxSemaphoreBuffer;
  return queue_new(1, 0, 0);
}
SemaphoreHandle_t xSemaphoreCreateCounting(const UBaseType_t uxMaxCount,
                                           const UBaseType_t uxInitialCount) {
  return queue_new(uxMaxCount, 0, uxInitialCount);
}
BaseType_t xSemaphoreTake(SemaphoreHandle_t xSemaphore, TickType_t xBlockTime) {
  return queue_get(xSemaphore, NULL, 0, xBlockTime);
}
BaseType_t xSemaphoreGive(SemaphoreHandle_t xSemaphore) {
  return queue_put(xSemaphore, NULL, 0, 0);
}
BaseType_t xSemaphoreTakeFromISR(SemaphoreHandle_t xSemaphore,
                                 BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_get(xSemaphore, NULL, 0, 0);
}
BaseType_t xSemaphoreGiveFromISR(SemaphoreHandle_t xSemaphore,
                                 BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_put(xSemaphore, NULL, 0, 0);
}

/* --- event groups ------------------------------------------------------------------- */

typedef struct {
  EventBits_t bits;
} fw_event_group;

EventGroupHandle_t xEventGroupCreate(void) { return zalloc(sizeof(fw_event_group)); }
EventBits_t xEventGroupSetBits(EventGroupHandle_t xEventGroup, const EventBits_t uxBitsToSet) {
  fw_event_group *g = (fw_event_group *)xEventGroup;
  g->bits |= uxBitsToSet;
  const EventBits_t bits = g->bits;
  crazysim_fw_sched_wake(g);
  return bits;
}
EventBits_t xEventGroupClearBits(EventGroupHandle_t xEventGroup, const EventBits_t uxBitsToClear) {
  fw_event_group *g = (fw_event_group *)xEventGroup;
  const EventBits_t before = g->bits;
  g->bits &= ~uxBitsToClear;
  return before;
}
EventBits_t xEventGroupGetBits(EventGroupHandle_t xEventGroup) {
  return ((fw_event_group *)xEventGroup)->bits;
}
EventBits_t xEventGroupWaitBits(EventGroupHandle_t xEventGroup, const EventBits_t uxBitsToWaitFor,
                                const BaseType_t xClearOnExit, const BaseType_t xWaitForAllBits,
                                TickType_t xTicksToWait) {
  fw_event_group *g = (fw_event_group *)xEventGroup;
  const TickType_t start = xTaskGetTickCount();
  for (;;) {
    const EventBits_t have = g->bits & uxBitsToWaitFor;
    const int met = xWaitForAllBits ? have == uxBitsToWaitFor : have != 0;
    const EventBits_t seen = g->bits;
    if (met) {
      if (xClearOnExit) g->bits &= ~uxBitsToWaitFor;
      return seen;
    }
    const TickType_t left = crazysim_fw_sched_remaining(start, xTicksToWait);
    if (left == 0 || !crazysim_fw_sched_block(g, left)) {
      const EventBits_t now = g->bits & uxBitsToWaitFor;
      if (!(xWaitForAllBits ? now == uxBitsToWaitFor : now != 0)) return g->bits;
    }
  }
}

/* --- software timers ---------------------------------------------------------------- */

/* Every timer in creation order; the service task (fw_sched.c) runs the due ones in order
 * of expiry, then creation. A command takes effect at once (the real kernel queues it to
 * the service task, which runs it before the next expiry: the same order on simulated
 * time, since code takes none). */
typedef struct fw_timer {
  const char *name;
  TickType_t period, expiry;
  UBaseType_t auto_reload;
  void *id;
  TimerCallbackFunction_t callback;
  int active;
  uint64_t created;
  struct fw_timer *next;
} fw_timer;

static fw_timer *timers;
static uint64_t timers_created;

typedef struct {
  PendedFunction_t fn;
  void *p1;
  uint32_t p2;
} fw_pended;
static fw_pended pended[configTIMER_QUEUE_LENGTH];
static int pended_count;

static TimerHandle_t timer_new(const char *name, TickType_t period, UBaseType_t auto_reload,
                               void *id, TimerCallbackFunction_t callback) {
  if (period == 0) return NULL;
  fw_timer *t = zalloc(sizeof *t);
  if (t == NULL) return NULL;
  t->name = name;
  t->period = period;
  t->auto_reload = auto_reload;
  t->id = id;
  t->callback = callback;
  t->created = ++timers_created;
  fw_timer **end = &timers;
  while (*end != NULL) end = &(*end)->next;
  *end = t;
  return (TimerHandle_t)t;
}

TimerHandle_t xTimerCreate(const char *const pcTimerName, const TickType_t xTimerPeriodInTicks,
                           const UBaseType_t uxAutoReload, void *const pvTimerID,
                           TimerCallbackFunction_t pxCallbackFunction) {
  return timer_new(pcTimerName, xTimerPeriodInTicks, uxAutoReload, pvTimerID, pxCallbackFunction);
}
TimerHandle_t xTimerCreateStatic(const char *const pcTimerName,
                                 const TickType_t xTimerPeriodInTicks,
                                 const UBaseType_t uxAutoReload, void *const pvTimerID,
                                 TimerCallbackFunction_t pxCallbackFunction,
                                 StaticTimer_t *pxTimerBuffer) {
  (void)pxTimerBuffer;
  return timer_new(pcTimerName, xTimerPeriodInTicks, uxAutoReload, pvTimerID, pxCallbackFunction);
}

static BaseType_t timer_arm(fw_timer *t) {
  t->expiry = xTaskGetTickCount() + t->period;
  t->active = 1;
  crazysim_fw_timers_changed();
  return pdPASS;
}

BaseType_t xTimerStart(TimerHandle_t xTimer, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  return timer_arm((fw_timer *)xTimer);
}
BaseType_t xTimerReset(TimerHandle_t xTimer, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  return timer_arm((fw_timer *)xTimer);
}
BaseType_t xTimerStop(TimerHandle_t xTimer, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  ((fw_timer *)xTimer)->active = 0;
  crazysim_fw_timers_changed();
  return pdPASS;
}
BaseType_t xTimerChangePeriod(TimerHandle_t xTimer, TickType_t xNewPeriod,
                              TickType_t xTicksToWait) {
  (void)xTicksToWait;
  fw_timer *t = (fw_timer *)xTimer;
  if (xNewPeriod == 0) return pdFAIL;
  t->period = xNewPeriod;
  return timer_arm(t); /* as FreeRTOS: changing the period starts a dormant timer */
}
BaseType_t xTimerStartFromISR(TimerHandle_t xTimer, BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return timer_arm((fw_timer *)xTimer);
}
BaseType_t xTimerResetFromISR(TimerHandle_t xTimer, BaseType_t *pxHigherPriorityTaskWoken) {
  return xTimerStartFromISR(xTimer, pxHigherPriorityTaskWoken);
}
BaseType_t xTimerStopFromISR(TimerHandle_t xTimer, BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return xTimerStop(xTimer, 0);
}
BaseType_t xTimerChangePeriodFromISR(TimerHandle_t xTimer, TickType_t xNewPeriod,
                                     BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return xTimerChangePeriod(xTimer, xNewPeriod, 0);
}
BaseType_t xTimerDelete(TimerHandle_t xTimer, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  fw_timer *t = (fw_timer *)xTimer;
  for (fw_timer **p = &timers; *p != NULL; p = &(*p)->next) {
    if (*p == t) {
      *p = t->next;
      break;
    }
  }
  vPortFree(t);
  crazysim_fw_timers_changed();
  return pdPASS;
}
BaseType_t xTimerIsTimerActive(TimerHandle_t xTimer) {
  return ((fw_timer *)xTimer)->active ? pdTRUE : pdFALSE;
}
void *pvTimerGetTimerID(const TimerHandle_t xTimer) { return ((const fw_timer *)xTimer)->id; }
void vTimerSetTimerID(TimerHandle_t xTimer, void *pvNewID) { ((fw_timer *)xTimer)->id = pvNewID; }
const char *pcTimerGetName(TimerHandle_t xTimer) { return ((fw_timer *)xTimer)->name; }
TickType_t xTimerGetPeriod(TimerHandle_t xTimer) { return ((fw_timer *)xTimer)->period; }
TickType_t xTimerGetExpiryTime(TimerHandle_t xTimer) { return ((fw_timer *)xTimer)->expiry; }
void vTimerSetReloadMode(TimerHandle_t xTimer, const UBaseType_t uxAutoReload) {
  ((fw_timer *)xTimer)->auto_reload = uxAutoReload;
}
UBaseType_t uxTimerGetReloadMode(TimerHandle_t xTimer) { return ((fw_timer *)xTimer)->auto_reload; }

BaseType_t xTimerPendFunctionCall(PendedFunction_t xFunctionToPend, void *pvParameter1,
                                  uint32_t ulParameter2, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  if (pended_count == configTIMER_QUEUE_LENGTH) return pdFAIL;
  pended[pended_count].fn = xFunctionToPend;
  pended[pended_count].p1 = pvParameter1;
  pended[pended_count].p2 = ulParameter2;
  ++pended_count;
  crazysim_fw_timers_changed();
  return pdPASS;
}
BaseType_t xTimerPendFunctionCallFromISR(PendedFunction_t xFunctionToPend, void *pvParameter1,
                                         uint32_t ulParameter2,
                                         BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return xTimerPendFunctionCall(xFunctionToPend, pvParameter1, ulParameter2, 0);
}

/* Before `b` in the service's order: earlier expiry (modulo the tick's wrap, from `now`),
 * then earlier creation. */
static int due_before(const fw_timer *a, const fw_timer *b, TickType_t now) {
  const TickType_t da = a->expiry - now, db = b->expiry - now;
  if ((int32_t)da != (int32_t)db) return (int32_t)da < (int32_t)db;
  return a->created < b->created;
}

TickType_t crazysim_fw_timers_next(int *any) {
  const TickType_t now = xTaskGetTickCount();
  if (pended_count > 0) {
    *any = 1;
    return now;
  }
  const fw_timer *first = NULL;
  for (const fw_timer *t = timers; t != NULL; t = t->next)
    if (t->active && (first == NULL || due_before(t, first, now))) first = t;
  *any = first != NULL;
  return first != NULL ? first->expiry : 0;
}

void crazysim_fw_timers_run(TickType_t now) {
  while (pended_count > 0) {
    const fw_pended p = pended[0];
    --pended_count;
    memmove(pended, pended + 1, (size_t)pended_count * sizeof pended[0]);
    p.fn(p.p1, p.p2);
  }
  for (;;) {
    fw_timer *first = NULL;
    for (fw_timer *t = timers; t != NULL; t = t->next)
      if (t->active && (int32_t)(t->expiry - now) <= 0 &&
          (first == NULL || due_before(t, first, now)))
        first = t;
    if (first == NULL) return;
    if (first->auto_reload) {
      first->expiry += first->period;
    } else {
      first->active = 0;
    }
    first->callback((TimerHandle_t)first);
  }
}
