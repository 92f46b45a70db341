// task.h: creating and ending a drone's app tasks, their handles, names and stack use.
// The tasks themselves are coroutines of the drone's scheduler (runtime/apps/app_tasks.h).
#include <cstdint>

#include "firmware/sdk/app_context.h"
#include "firmware/sdk/sdk_wait.h"
#include "task.h"

using crazysim::fw::sdk::AppContext;
using crazysim::fw::sdk::current;
using crazysim::fw::sdk::task_handle;
using crazysim::fw::sdk::task_of;

namespace {

TaskHandle_t create(TaskFunction_t fn, const char* name, void* arg) {
  AppContext* c = current();
  if (c == nullptr || c->tasks == nullptr || fn == nullptr) return nullptr;
  return task_handle(c->tasks->create_task(fn, arg, name ? name : "task"));
}

// NULL means the calling task.
int task_or_self(TaskHandle_t handle) {
  if (handle != nullptr) return task_of(handle);
  AppContext* c = current();
  return c && c->tasks ? c->tasks->running_task() : -1;
}

}  // namespace

extern "C" {

BaseType_t xTaskCreate(TaskFunction_t fn, const char* const name, const uint32_t, void* const arg,
                       UBaseType_t, TaskHandle_t* const created) {
  TaskHandle_t t = create(fn, name, arg);
  if (created) *created = t;
  return t ? pdPASS : pdFAIL;
}

TaskHandle_t xTaskCreateStatic(TaskFunction_t fn, const char* const name, const uint32_t,
                               void* const arg, UBaseType_t, StackType_t* const,
                               StaticTask_t* const) {
  return create(fn, name, arg);
}

void vTaskDelete(TaskHandle_t task) {
  AppContext* c = current();
  if (c == nullptr || c->tasks == nullptr || !c->tasks->in_task()) return;
  if (task == nullptr || task_of(task) == c->tasks->running_task()) c->tasks->end_task();
  // Deleting another task is not supported: it keeps running.
}

TaskHandle_t xTaskGetCurrentTaskHandle(void) {
  AppContext* c = current();
  return c && c->tasks ? task_handle(c->tasks->running_task()) : nullptr;
}

char* pcTaskGetName(TaskHandle_t task) {
  AppContext* c = current();
  if (c == nullptr || c->tasks == nullptr) return nullptr;
  // FreeRTOS returns a char*; the name must not be written through it.
  return const_cast<char*>(c->tasks->task_name(task_or_self(task)));
}

UBaseType_t uxTaskGetStackHighWaterMark(TaskHandle_t task) {
  AppContext* c = current();
  if (c == nullptr || c->tasks == nullptr) return 0;
  const long bytes = c->tasks->stack_never_used_bytes(task_or_self(task));
  if (bytes < 0) return 0;
  // Rounded down to whole KiB: the host's own frames under the app's (the C library's
  // allocator, the task switch) vary by a few words with the thread a task last ran on,
  // and the answer must not depend on the thread count.
  constexpr long kGrain = 1024;
  return static_cast<UBaseType_t>(bytes / kGrain * kGrain) / sizeof(StackType_t);
}

}  // extern "C"
