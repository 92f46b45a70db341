/* Test app: the rest of the FreeRTOS API a Crazyflie app uses. A task and a queue from the
 * firmware's STATIC_MEM_* macros; a periodic software timer (10 ticks, stopped after its
 * 10th call) and a one-shot one (25 ticks) that deletes itself; an event group where one
 * set releases two waiters that clear the bit, a three-task rendezvous (xEventGroupSync)
 * and a wait that times out; a recursive mutex; task names, handles and stack use. */
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "event_groups.h"
#include "log.h"
#include "queue.h"
#include "semphr.h"
#include "static_mem.h"
#include "task.h"
#include "timers.h"

#define BIT_GO (1u << 0)
#define BIT_WORKER (1u << 1)
#define BIT_HELPER (1u << 2)
#define BIT_MAIN (1u << 3)
#define BIT_NEVER (1u << 5)

STATIC_MEM_TASK_ALLOC(worker, 300);
STATIC_MEM_QUEUE_ALLOC(numbers, 4, sizeof(uint32_t));

static QueueHandle_t numbersQueue;
static EventGroupHandle_t events;
static SemaphoreHandle_t recursive;
static TaskHandle_t workerHandle;
static TickType_t timersStart;

static uint32_t queueSum, handleOk, periodicFires, periodicFirst, periodicLast, oneShotFires,
    oneShotAt, oneShotIdOk, serviceNameOk, released, goCleared, syncDone, syncValue, timeoutTicks,
    timeoutValue, recursiveOk, stackWords;

static int named(const char *name, const char *expected) {
  if (name == 0) return 0;
  while (*name && *name == *expected) {
    ++name;
    ++expected;
  }
  return *name == *expected;
}

static void onPeriodic(TimerHandle_t t) {
  const TickType_t at = xTaskGetTickCount() - timersStart;
  if (++periodicFires == 1) periodicFirst = at;
  periodicLast = at;
  if (named(pcTaskGetName(NULL), "Tmr Svc")) serviceNameOk = 1;
  if (periodicFires == 10) xTimerStop(t, 0);
}

static void onOneShot(TimerHandle_t t) {
  ++oneShotFires;
  oneShotAt = xTaskGetTickCount() - timersStart;
  if (pvTimerGetTimerID(t) == (void *)&oneShotFires) oneShotIdOk = 1;
  xTimerDelete(t, 0);
}

static void waitForGoThenMeet(EventBits_t mine) {
  if (xEventGroupWaitBits(events, BIT_GO, pdTRUE, pdTRUE, portMAX_DELAY) & BIT_GO) ++released;
  xEventGroupSync(events, mine, BIT_WORKER | BIT_HELPER | BIT_MAIN, portMAX_DELAY);
  ++syncDone;
}

static void worker(void *arg) {
  (void)arg;
  if (named(pcTaskGetName(NULL), "worker") && xTaskGetCurrentTaskHandle() == workerHandle)
    handleOk = 1;
  for (uint32_t i = 1; i <= 10; ++i) xQueueSend(numbersQueue, &i, portMAX_DELAY);
  waitForGoThenMeet(BIT_WORKER);
  while (1) vTaskDelay(M2T(1000));
}

static void helper(void *arg) {
  (void)arg;
  waitForGoThenMeet(BIT_HELPER);
  while (1) vTaskDelay(M2T(1000));
}

void appMain() {
  numbersQueue = STATIC_MEM_QUEUE_CREATE(numbers);
  events = xEventGroupCreate();
  recursive = xSemaphoreCreateRecursiveMutex();
  workerHandle = STATIC_MEM_TASK_CREATE(worker, worker, "worker", NULL, 1);
  xTaskCreate(helper, "helper", 300, NULL, 1, NULL);

  TimerHandle_t periodic = xTimerCreate("periodic", M2T(10), pdTRUE, NULL, onPeriodic);
  TimerHandle_t oneShot = xTimerCreate("oneshot", M2T(25), pdFALSE, &oneShotFires, onOneShot);
  timersStart = xTaskGetTickCount();
  xTimerStart(periodic, 0);
  xTimerStart(oneShot, 0);

  for (int i = 0; i < 10; ++i) {
    uint32_t v = 0;
    xQueueReceive(numbersQueue, &v, portMAX_DELAY);
    queueSum += v;
  }
  vTaskDelay(M2T(5)); /* both tasks now wait for GO */
  xEventGroupSetBits(events, BIT_GO);
  if ((xEventGroupGetBits(events) & BIT_GO) == 0) goCleared = 1;
  vTaskDelay(M2T(5)); /* both now wait at the rendezvous: this task arrives last */
  syncValue = xEventGroupSync(events, BIT_MAIN, BIT_WORKER | BIT_HELPER | BIT_MAIN, M2T(100));
  ++syncDone;

  const TickType_t start = xTaskGetTickCount();
  timeoutValue = xEventGroupWaitBits(events, BIT_NEVER, pdFALSE, pdFALSE, M2T(30));
  timeoutTicks = xTaskGetTickCount() - start;

  int ok = xSemaphoreTakeRecursive(recursive, 0) == pdTRUE;
  ok = ok && xSemaphoreTakeRecursive(recursive, 0) == pdTRUE;
  ok = ok && xSemaphoreGiveRecursive(recursive) == pdTRUE && uxSemaphoreGetCount(recursive) == 0;
  ok = ok && xSemaphoreGiveRecursive(recursive) == pdTRUE && uxSemaphoreGetCount(recursive) == 1;
  ok = ok && xSemaphoreGiveRecursive(recursive) == pdFALSE; /* no longer its holder */
  recursiveOk = ok;
  stackWords = uxTaskGetStackHighWaterMark(NULL);
  while (1) vTaskDelay(M2T(1000));
}

LOG_GROUP_START(rtos)
LOG_ADD(LOG_UINT32, queueSum, &queueSum)
LOG_ADD(LOG_UINT32, handleOk, &handleOk)
LOG_ADD(LOG_UINT32, periodicFires, &periodicFires)
LOG_ADD(LOG_UINT32, periodicFirst, &periodicFirst)
LOG_ADD(LOG_UINT32, periodicLast, &periodicLast)
LOG_ADD(LOG_UINT32, oneShotFires, &oneShotFires)
LOG_ADD(LOG_UINT32, oneShotAt, &oneShotAt)
LOG_ADD(LOG_UINT32, oneShotIdOk, &oneShotIdOk)
LOG_ADD(LOG_UINT32, serviceNameOk, &serviceNameOk)
LOG_ADD(LOG_UINT32, released, &released)
LOG_ADD(LOG_UINT32, goCleared, &goCleared)
LOG_ADD(LOG_UINT32, syncDone, &syncDone)
LOG_ADD(LOG_UINT32, syncValue, &syncValue)
LOG_ADD(LOG_UINT32, timeoutTicks, &timeoutTicks)
LOG_ADD(LOG_UINT32, timeoutValue, &timeoutValue)
LOG_ADD(LOG_UINT32, recursiveOk, &recursiveOk)
LOG_ADD(LOG_UINT32, stackWords, &stackWords)
LOG_GROUP_STOP(rtos)
