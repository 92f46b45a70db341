// queue.h and semphr.h: a drone's queues and semaphores, waiting on simulated time (the
// calling task sleeps a tick at a time, as vTaskDelay does) until it gets what it waits
// for or its wait runs out.
#include <cstring>
#include <memory>

#include "firmware/sdk/app_context.h"
#include "firmware/sdk/sdk_wait.h"
#include "firmware/stack.h"
#include "queue.h"
#include "semphr.h"
#include "task.h"

using crazysim::fw::sdk::AppContext;
using crazysim::fw::sdk::current;
using crazysim::fw::sdk::SdkQueue;
using crazysim::fw::sdk::wait_for;

namespace {

SdkQueue* as_queue(QueueHandle_t q) { return static_cast<SdkQueue*>(q); }

QueueHandle_t create(UBaseType_t length, UBaseType_t item_size, UBaseType_t initial) {
  AppContext* c = current();
  if (c == nullptr || length == 0) return nullptr;
  auto q = std::make_unique<SdkQueue>();
  q->length = length;
  q->item_size = item_size;
  for (UBaseType_t i = 0; i < initial && i < length; ++i) q->items.emplace_back();
  c->queues.push_back(std::move(q));
  return c->queues.back().get();
}

BaseType_t send(QueueHandle_t handle, const void* item, TickType_t wait, bool front) {
  SdkQueue* q = as_queue(handle);
  if (q == nullptr) return pdFALSE;
  if (!wait_for(wait, [q] { return q->items.size() < q->length; })) return errQUEUE_FULL;
  std::vector<unsigned char> bytes(q->item_size);
  if (q->item_size > 0 && item != nullptr) std::memcpy(bytes.data(), item, q->item_size);
  if (front) {
    q->items.push_front(std::move(bytes));
  } else {
    q->items.push_back(std::move(bytes));
  }
  return pdTRUE;
}

BaseType_t receive(QueueHandle_t handle, void* buffer, TickType_t wait, bool remove) {
  SdkQueue* q = as_queue(handle);
  if (q == nullptr) return pdFALSE;
  if (!wait_for(wait, [q] { return !q->items.empty(); })) return errQUEUE_EMPTY;
  if (q->item_size > 0 && buffer != nullptr) {
    std::memcpy(buffer, q->items.front().data(), q->item_size);
  }
  if (remove) q->items.pop_front();
  return pdTRUE;
}

}  // namespace

extern "C" {

QueueHandle_t xQueueCreate(const UBaseType_t length, const UBaseType_t item_size) {
  return create(length, item_size, 0);
}

QueueHandle_t xQueueCreateStatic(const UBaseType_t length, const UBaseType_t item_size, uint8_t*,
                                 StaticQueue_t*) {
  return create(length, item_size, 0);
}

void vQueueDelete(QueueHandle_t handle) {
  AppContext* c = current();
  if (c == nullptr) return;
  for (auto it = c->queues.begin(); it != c->queues.end(); ++it) {
    if (it->get() == handle) {
      c->queues.erase(it);
      return;
    }
  }
}

BaseType_t xQueueSend(QueueHandle_t q, const void* const item, TickType_t wait) {
  return send(q, item, wait, false);
}
BaseType_t xQueueSendToBack(QueueHandle_t q, const void* const item, TickType_t wait) {
  return send(q, item, wait, false);
}
BaseType_t xQueueSendToFront(QueueHandle_t q, const void* const item, TickType_t wait) {
  return send(q, item, wait, true);
}

BaseType_t xQueueOverwrite(QueueHandle_t handle, const void* const item) {
  SdkQueue* q = as_queue(handle);
  if (q == nullptr) return pdFALSE;
  if (!q->items.empty()) q->items.pop_back();
  return send(handle, item, 0, false);
}

BaseType_t xQueueReceive(QueueHandle_t q, void* const buffer, TickType_t wait) {
  return receive(q, buffer, wait, true);
}
BaseType_t xQueuePeek(QueueHandle_t q, void* const buffer, TickType_t wait) {
  return receive(q, buffer, wait, false);
}

UBaseType_t uxQueueMessagesWaiting(const QueueHandle_t handle) {
  SdkQueue* q = as_queue(handle);
  return q ? static_cast<UBaseType_t>(q->items.size()) : 0;
}

UBaseType_t uxQueueSpacesAvailable(const QueueHandle_t handle) {
  SdkQueue* q = as_queue(handle);
  return q ? static_cast<UBaseType_t>(q->length - q->items.size()) : 0;
}

BaseType_t xQueueReset(QueueHandle_t handle) {
  if (SdkQueue* q = as_queue(handle)) q->items.clear();
  return pdPASS;
}

BaseType_t xQueueSendFromISR(QueueHandle_t q, const void* const item, BaseType_t* const woken) {
  if (woken != nullptr) *woken = pdFALSE;
  return send(q, item, 0, false);
}

BaseType_t xQueueReceiveFromISR(QueueHandle_t q, void* const buffer, BaseType_t* const woken) {
  if (woken != nullptr) *woken = pdFALSE;
  return receive(q, buffer, 0, true);
}

SemaphoreHandle_t xSemaphoreCreateBinary(void) { return create(1, 0, 0); }
SemaphoreHandle_t xSemaphoreCreateMutex(void) { return create(1, 0, 1); }
SemaphoreHandle_t xSemaphoreCreateCounting(const UBaseType_t max_count,
                                           const UBaseType_t initial_count) {
  return create(max_count, 0, initial_count);
}
SemaphoreHandle_t xSemaphoreCreateRecursiveMutex(void) { return create(1, 0, 1); }
SemaphoreHandle_t xSemaphoreCreateBinaryStatic(StaticSemaphore_t*) { return create(1, 0, 0); }
SemaphoreHandle_t xSemaphoreCreateMutexStatic(StaticSemaphore_t*) { return create(1, 0, 1); }
SemaphoreHandle_t xSemaphoreCreateRecursiveMutexStatic(StaticSemaphore_t*) {
  return create(1, 0, 1);
}
SemaphoreHandle_t xSemaphoreCreateCountingStatic(const UBaseType_t max_count,
                                                 const UBaseType_t initial_count,
                                                 StaticSemaphore_t*) {
  return create(max_count, 0, initial_count);
}

BaseType_t xSemaphoreTakeRecursive(SemaphoreHandle_t m, TickType_t wait) {
  SdkQueue* q = as_queue(m);
  AppContext* c = current();
  if (q == nullptr || c == nullptr || c->tasks == nullptr) return pdFALSE;
  const int me = c->tasks->running_task();
  if (me >= 0 && q->holder == me) {
    ++q->depth;
    return pdTRUE;
  }
  if (receive(m, nullptr, wait, true) != pdTRUE) return pdFALSE;
  q->holder = me;
  q->depth = 1;
  return pdTRUE;
}

BaseType_t xSemaphoreGiveRecursive(SemaphoreHandle_t m) {
  SdkQueue* q = as_queue(m);
  AppContext* c = current();
  if (q == nullptr || c == nullptr || c->tasks == nullptr) return pdFALSE;
  if (q->depth == 0 || q->holder != c->tasks->running_task()) return pdFALSE;  // not its holder
  if (--q->depth > 0) return pdTRUE;
  q->holder = -1;
  return send(m, nullptr, 0, false);
}

BaseType_t xSemaphoreTake(SemaphoreHandle_t s, TickType_t wait) {
  return receive(s, nullptr, wait, true);
}
BaseType_t xSemaphoreGive(SemaphoreHandle_t s) { return send(s, nullptr, 0, false); }
BaseType_t xSemaphoreGiveFromISR(SemaphoreHandle_t s, BaseType_t* const woken) {
  if (woken != nullptr) *woken = pdFALSE;
  return send(s, nullptr, 0, false);
}
UBaseType_t uxSemaphoreGetCount(SemaphoreHandle_t s) { return uxQueueMessagesWaiting(s); }
void vSemaphoreDelete(SemaphoreHandle_t s) { vQueueDelete(s); }

}  // extern "C"
