// How the SDK's blocking calls wait (queues, semaphores, event groups): the calling task
// sleeps a tick at a time on simulated time until what it waits for is there or its wait
// in ticks has run out.
#pragma once

#include "FreeRTOS.h"
#include "firmware/sdk/app_context.h"
#include "task.h"

namespace crazysim::fw::sdk {

// True once `ready()`; false when the wait ran out or the caller cannot wait (a wait of 0,
// or not in a task: the stabilizer must not block).
template <class Ready>
bool wait_for(TickType_t wait, Ready ready) {
  if (ready()) return true;
  AppContext* c = current();
  if (wait == 0 || c == nullptr || c->tasks == nullptr || !c->tasks->in_task()) return false;
  const TickType_t start = xTaskGetTickCount();
  while (!ready()) {
    if (wait != portMAX_DELAY && xTaskGetTickCount() - start >= wait) return false;
    vTaskDelay(1);
  }
  return true;
}

// A task's handle: its number + 1 (NULL is "the calling task" in FreeRTOS's API).
inline TaskHandle_t task_handle(int task) {
  return task < 0 ? nullptr : reinterpret_cast<TaskHandle_t>(static_cast<std::intptr_t>(task) + 1);
}
inline int task_of(TaskHandle_t handle) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(handle)) - 1;
}

}  // namespace crazysim::fw::sdk
