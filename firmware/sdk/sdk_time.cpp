// task.h, usec_time.h, system.h: time is the drone's simulated time since boot (1 tick =
// 1 ms); vTaskDelay suspends the calling task until that tick (runtime/apps).
#include <cstdint>

#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"
#include "system.h"
#include "task.h"
#include "usec_time.h"

using crazysim::fw::sdk::AppContext;
using crazysim::fw::sdk::current;

namespace {

std::uint32_t now_ticks() {
  AppContext* c = current();
  return c && c->stack ? c->stack->tick_count() : 0;
}

// Suspends the calling task; from the stabilizer (a controller) it is a misuse that ends
// the run once the call returns, as it would hang the real stabilizer task.
void delay_until(std::uint32_t wake) {
  AppContext* c = current();
  if (c == nullptr) return;
  if (c->tasks == nullptr || !c->tasks->in_task()) {
    if (c->misuse.empty()) c->misuse = "vTaskDelay called outside a task (from the stabilizer)";
    return;
  }
  c->tasks->delay_until(wake);
}

}  // namespace

extern "C" {

TickType_t xTaskGetTickCount(void) { return now_ticks(); }
TickType_t xTaskGetTickCountFromISR(void) { return now_ticks(); }

uint64_t usecTimestamp(void) { return static_cast<std::uint64_t>(now_ticks()) * 1000u; }

void vTaskDelay(const TickType_t ticks) {
  if (ticks == 0) {
    delay_until(now_ticks() + 1);  // a yield: the task resumes on the next tick
    return;
  }
  delay_until(now_ticks() + ticks);
}

void vTaskYield(void) { delay_until(now_ticks() + 1); }

BaseType_t xTaskDelayUntil(TickType_t* const previous_wake, const TickType_t increment) {
  const std::uint32_t wake = *previous_wake + increment;
  *previous_wake = wake;
  const std::uint32_t now = now_ticks();
  if (static_cast<std::int32_t>(wake - now) <= 0) return pdFALSE;  // already late: no delay
  delay_until(wake);
  return pdTRUE;
}

void vTaskDelayUntil(TickType_t* const previous_wake, const TickType_t increment) {
  xTaskDelayUntil(previous_wake, increment);
}

void systemWaitStart(void) {}
bool systemTest(void) { return true; }

}  // extern "C"
