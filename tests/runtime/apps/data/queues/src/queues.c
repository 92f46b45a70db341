/* Test app: FreeRTOS queues and semaphores on simulated time. A producer task sends
 * 1..20 every 5 ms into a queue of 4; a consumer blocks on it and sums; the producer gives
 * a binary semaphore when done and appMain, blocked on it, then checks a full queue, an
 * empty one with a timeout, and a mutex. */
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "log.h"
#include "queue.h"
#include "semphr.h"
#include "task.h"

static QueueHandle_t numbers;
static SemaphoreHandle_t finished, lock;
static uint32_t sum, received, doneAt, fullRefused, timeoutTicks, mutexOk;

static void producer(void *arg) {
  (void)arg;
  for (int32_t i = 1; i <= 20; ++i) {
    xQueueSend(numbers, &i, portMAX_DELAY);
    vTaskDelay(M2T(5));
  }
  xSemaphoreGive(finished);
  vTaskDelete(NULL);
}

static void consumer(void *arg) {
  (void)arg;
  int32_t v;
  while (xQueueReceive(numbers, &v, portMAX_DELAY) == pdTRUE) {
    sum += (uint32_t)v;
    received++;
  }
}

void appMain() {
  numbers = xQueueCreate(4, sizeof(int32_t));
  finished = xSemaphoreCreateBinary();
  lock = xSemaphoreCreateMutex();
  xTaskCreate(producer, "producer", 200, NULL, 1, NULL);
  xTaskCreate(consumer, "consumer", 200, NULL, 1, NULL);
  xSemaphoreTake(finished, portMAX_DELAY);
  doneAt = xTaskGetTickCount();
  vTaskDelay(M2T(20)); /* the consumer has taken the last one */

  QueueHandle_t small = xQueueCreate(2, sizeof(int32_t));
  int32_t x = 7;
  xQueueSend(small, &x, 0);
  xQueueSend(small, &x, 0);
  if (xQueueSend(small, &x, 0) == errQUEUE_FULL) fullRefused = 1;
  xQueueReset(small);
  const TickType_t start = xTaskGetTickCount();
  if (xQueueReceive(small, &x, M2T(30)) == pdFALSE) timeoutTicks = xTaskGetTickCount() - start;
  vQueueDelete(small);

  if (xSemaphoreTake(lock, 0) == pdTRUE && xSemaphoreTake(lock, 0) == pdFALSE &&
      xSemaphoreGive(lock) == pdTRUE && uxSemaphoreGetCount(lock) == 1) {
    mutexOk = 1;
  }
  while (1) vTaskDelay(M2T(1000));
}

LOG_GROUP_START(queues)
LOG_ADD(LOG_UINT32, sum, &sum)
LOG_ADD(LOG_UINT32, received, &received)
LOG_ADD(LOG_UINT32, doneAt, &doneAt)
LOG_ADD(LOG_UINT32, fullRefused, &fullRefused)
LOG_ADD(LOG_UINT32, timeoutTicks, &timeoutTicks)
LOG_ADD(LOG_UINT32, mutexOk, &mutexOk)
LOG_GROUP_STOP(queues)
