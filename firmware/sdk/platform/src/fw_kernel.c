/* The FreeRTOS kernel of a linked checkout (crazysim firmware build's module): what is
 * cheap to make real is real, the rest aborts by name (crazysim_fw_platform.h).
 * - Real: the heap (glibc's allocator, counted against configTOTAL_HEAP_SIZE); queues, semaphores
 * and mutexes as item buffers; event groups; software timers' state (created, started, stopped,
 * period, ID; nothing fires them yet); the tick count (0 until a scheduler advances it with
 * crazysim_fw_set_tick_count).
 * - Placeholders: everything that needs a scheduler: creating or deleting a task, delays,
 *   a wait that cannot be satisfied at once (a receive from an empty queue with a timeout,
 *   a take of a taken semaphore, an event-group wait), yielding, the system state.
 * One module is loaded per drone (RTLD_LOCAL), so this file's statics are per drone. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "FreeRTOS.h"
#include "crazysim_fw_platform.h"
#include "event_groups.h"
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
  signal(SIGABRT, SIG_DFL);
  raise(SIGABRT);
  _Exit(134);
}

/* --- the tick --------------------------------------------------------------------- */

static TickType_t tick_count;

void crazysim_fw_set_tick_count(TickType_t ticks);
void crazysim_fw_set_tick_count(TickType_t ticks) { tick_count = ticks; }
TickType_t xTaskGetTickCount(void) { return tick_count; }
TickType_t xTaskGetTickCountFromISR(void) { return tick_count; }

/* --- the heap (heap_4's interface) -------------------------------------------------- */

typedef union {
  size_t size;
  max_align_t align;
} heap_header;

static size_t heap_used, heap_peak;

void *pvPortMalloc(size_t xSize) {
  if (xSize == 0 || heap_used + xSize > (size_t)configTOTAL_HEAP_SIZE) return NULL;
  heap_header *h = __libc_malloc(sizeof(heap_header) + xSize);
  if (h == NULL) return NULL;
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

static BaseType_t queue_put(fw_queue *q, const void *item, int front, TickType_t wait,
                            const char *fn) {
  if (q->count == q->length) {
    if (wait > 0) crazysim_fw_not_simulated(fn);
    return errQUEUE_FULL;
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
  return pdPASS;
}

static BaseType_t queue_get(fw_queue *q, void *buffer, int peek, TickType_t wait, const char *fn) {
  if (q->count == 0) {
    if (wait > 0) crazysim_fw_not_simulated(fn);
    return errQUEUE_EMPTY;
  }
  if (q->item_size > 0 && buffer != NULL)
    memcpy(buffer, q->items + q->head * q->item_size, q->item_size);
  if (!peek) {
    q->head = (q->head + 1) % q->length;
    q->count--;
  }
  return pdPASS;
}

BaseType_t xQueueSend(QueueHandle_t xQueue, const void *const pvItemToQueue,
                      TickType_t xTicksToWait) {
  return queue_put(xQueue, pvItemToQueue, 0, xTicksToWait, "xQueueSend (a wait for room)");
}
BaseType_t xQueueSendToBack(QueueHandle_t xQueue, const void *const pvItemToQueue,
                            TickType_t xTicksToWait) {
  return queue_put(xQueue, pvItemToQueue, 0, xTicksToWait, "xQueueSendToBack (a wait for room)");
}
BaseType_t xQueueSendToFront(QueueHandle_t xQueue, const void *const pvItemToQueue,
                             TickType_t xTicksToWait) {
  return queue_put(xQueue, pvItemToQueue, 1, xTicksToWait, "xQueueSendToFront (a wait for room)");
}
BaseType_t xQueueSendFromISR(QueueHandle_t xQueue, const void *const pvItemToQueue,
                             BaseType_t *const pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_put(xQueue, pvItemToQueue, 0, 0, "xQueueSendFromISR");
}
BaseType_t xQueueOverwrite(QueueHandle_t xQueue, const void *const pvItemToQueue) {
  fw_queue *q = xQueue;
  if (q->count == q->length) {
    q->head = 0;
    q->count = 0;
  }
  return queue_put(q, pvItemToQueue, 0, 0, "xQueueOverwrite");
}
BaseType_t xQueueReceive(QueueHandle_t xQueue, void *const pvBuffer, TickType_t xTicksToWait) {
  return queue_get(xQueue, pvBuffer, 0, xTicksToWait, "xQueueReceive (a wait for an item)");
}
BaseType_t xQueuePeek(QueueHandle_t xQueue, void *const pvBuffer, TickType_t xTicksToWait) {
  return queue_get(xQueue, pvBuffer, 1, xTicksToWait, "xQueuePeek (a wait for an item)");
}
BaseType_t xQueueReceiveFromISR(QueueHandle_t xQueue, void *const pvBuffer,
                                BaseType_t *const pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_get(xQueue, pvBuffer, 0, 0, "xQueueReceiveFromISR");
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
  return queue_get(xSemaphore, NULL, 0, xBlockTime, "xSemaphoreTake (a wait for a give)");
}
BaseType_t xSemaphoreGive(SemaphoreHandle_t xSemaphore) {
  return queue_put(xSemaphore, NULL, 0, 0, "xSemaphoreGive");
}
BaseType_t xSemaphoreTakeFromISR(SemaphoreHandle_t xSemaphore,
                                 BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_get(xSemaphore, NULL, 0, 0, "xSemaphoreTakeFromISR");
}
BaseType_t xSemaphoreGiveFromISR(SemaphoreHandle_t xSemaphore,
                                 BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken) *pxHigherPriorityTaskWoken = pdFALSE;
  return queue_put(xSemaphore, NULL, 0, 0, "xSemaphoreGiveFromISR");
}

/* --- event groups ------------------------------------------------------------------- */

typedef struct {
  EventBits_t bits;
} fw_event_group;

EventGroupHandle_t xEventGroupCreate(void) { return zalloc(sizeof(fw_event_group)); }
EventBits_t xEventGroupSetBits(EventGroupHandle_t xEventGroup, const EventBits_t uxBitsToSet) {
  fw_event_group *g = (fw_event_group *)xEventGroup;
  g->bits |= uxBitsToSet;
  return g->bits;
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
  const EventBits_t have = g->bits & uxBitsToWaitFor;
  const int met = xWaitForAllBits ? have == uxBitsToWaitFor : have != 0;
  const EventBits_t seen = g->bits;
  if (met) {
    if (xClearOnExit) g->bits &= ~uxBitsToWaitFor;
  } else if (xTicksToWait > 0) {
    crazysim_fw_not_simulated("xEventGroupWaitBits (a wait for bits)");
  }
  return seen;
}

/* --- software timers ---------------------------------------------------------------- */

typedef struct {
  const char *name;
  TickType_t period;
  UBaseType_t auto_reload;
  void *id;
  TimerCallbackFunction_t callback;
  int active;
} fw_timer;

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
BaseType_t xTimerStart(TimerHandle_t xTimer, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  ((fw_timer *)xTimer)->active = 1;
  return pdPASS;
}
BaseType_t xTimerStop(TimerHandle_t xTimer, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  ((fw_timer *)xTimer)->active = 0;
  return pdPASS;
}
BaseType_t xTimerChangePeriod(TimerHandle_t xTimer, TickType_t xNewPeriod,
                              TickType_t xTicksToWait) {
  (void)xTicksToWait;
  fw_timer *t = (fw_timer *)xTimer;
  if (xNewPeriod == 0) return pdFAIL;
  t->period = xNewPeriod;
  t->active = 1; /* as FreeRTOS: changing the period starts a dormant timer */
  return pdPASS;
}
BaseType_t xTimerDelete(TimerHandle_t xTimer, TickType_t xTicksToWait) {
  (void)xTicksToWait;
  vPortFree(xTimer);
  return pdPASS;
}
BaseType_t xTimerIsTimerActive(TimerHandle_t xTimer) {
  return ((fw_timer *)xTimer)->active ? pdTRUE : pdFALSE;
}
void *pvTimerGetTimerID(const TimerHandle_t xTimer) { return ((const fw_timer *)xTimer)->id; }

/* Tasks, delays and the scheduler: placeholders in fw_placeholders.c. */
