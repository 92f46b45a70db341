// timers.h: software timers on simulated ticks. The first timer adds the timer service task
// to the drone's app tasks; every tick it calls the callbacks whose expiry has come, in the
// order the timers were created, and reloads the auto-reload ones from their expiry (so a
// periodic timer does not drift).
#include <algorithm>
#include <cstdint>
#include <memory>

#include "firmware/sdk/app_context.h"
#include "firmware/sdk/sdk_wait.h"
#include "task.h"
#include "timers.h"

using crazysim::fw::sdk::AppContext;
using crazysim::fw::sdk::current;
using crazysim::fw::sdk::SdkTimer;

namespace {

constexpr const char* kServiceTaskName = "Tmr Svc";  // FreeRTOS's name for it

SdkTimer* as_timer(TimerHandle_t t) { return static_cast<SdkTimer*>(t); }

bool due(const SdkTimer& t, std::uint32_t now) {
  return t.active && static_cast<std::int32_t>(now - t.expiry_tick) >= 0;
}

void timer_service(void*) {
  for (;;) {
    AppContext* c = current();
    const std::uint32_t now = xTaskGetTickCount();
    // By index: a callback may create timers (the vector grows) or delete them (the
    // timer only leaves the list below, after the pass).
    for (std::size_t i = 0; i < c->timers.size(); ++i) {
      SdkTimer* t = c->timers[i].get();
      while (due(*t, now)) {
        if (t->auto_reload) {
          t->expiry_tick += t->period_ticks;
        } else {
          t->active = false;
        }
        t->callback(t);
      }
    }
    c->timers.erase(std::remove_if(c->timers.begin(), c->timers.end(),
                                   [](const std::unique_ptr<SdkTimer>& t) { return !t->callback; }),
                    c->timers.end());
    vTaskDelay(1);
  }
}

TimerHandle_t create(const char* name, TickType_t period, UBaseType_t auto_reload, void* id,
                     TimerCallbackFunction_t callback) {
  AppContext* c = current();
  if (c == nullptr || c->tasks == nullptr || period == 0 || callback == nullptr) return nullptr;
  if (c->timer_task < 0) {
    c->timer_task = c->tasks->create_task(&timer_service, nullptr, kServiceTaskName);
    if (c->timer_task < 0) return nullptr;
  }
  auto t = std::make_unique<SdkTimer>();
  t->name = name ? name : "";
  t->period_ticks = period;
  t->auto_reload = auto_reload != 0;
  t->id = id;
  t->callback = callback;
  c->timers.push_back(std::move(t));
  return c->timers.back().get();
}

// Start, reset and change period: the period counts from now.
BaseType_t start(TimerHandle_t handle) {
  SdkTimer* t = as_timer(handle);
  if (t == nullptr || t->callback == nullptr) return pdFAIL;
  t->active = true;
  t->expiry_tick = xTaskGetTickCount() + t->period_ticks;
  return pdPASS;
}

BaseType_t stop(TimerHandle_t handle) {
  SdkTimer* t = as_timer(handle);
  if (t == nullptr || t->callback == nullptr) return pdFAIL;
  t->active = false;
  return pdPASS;
}

BaseType_t change_period(TimerHandle_t handle, TickType_t period) {
  SdkTimer* t = as_timer(handle);
  if (t == nullptr || t->callback == nullptr || period == 0) return pdFAIL;
  t->period_ticks = period;
  return start(handle);
}

void from_isr(BaseType_t* woken) {
  if (woken != nullptr) *woken = pdFALSE;
}

}  // namespace

extern "C" {

TimerHandle_t xTimerCreate(const char* const name, const TickType_t period,
                           const UBaseType_t auto_reload, void* const id,
                           TimerCallbackFunction_t callback) {
  return create(name, period, auto_reload, id, callback);
}

TimerHandle_t xTimerCreateStatic(const char* const name, const TickType_t period,
                                 const UBaseType_t auto_reload, void* const id,
                                 TimerCallbackFunction_t callback, StaticTimer_t*) {
  return create(name, period, auto_reload, id, callback);
}

BaseType_t xTimerStart(TimerHandle_t t, TickType_t) { return start(t); }
BaseType_t xTimerReset(TimerHandle_t t, TickType_t) { return start(t); }
BaseType_t xTimerStop(TimerHandle_t t, TickType_t) { return stop(t); }
BaseType_t xTimerChangePeriod(TimerHandle_t t, TickType_t period, TickType_t) {
  return change_period(t, period);
}

// The timer leaves the list at the service task's next pass; until then its handle is
// still valid memory, but every call on it fails.
BaseType_t xTimerDelete(TimerHandle_t handle, TickType_t) {
  SdkTimer* t = as_timer(handle);
  if (t == nullptr || t->callback == nullptr) return pdFAIL;
  t->active = false;
  t->callback = nullptr;
  return pdPASS;
}

BaseType_t xTimerStartFromISR(TimerHandle_t t, BaseType_t* woken) {
  from_isr(woken);
  return start(t);
}
BaseType_t xTimerResetFromISR(TimerHandle_t t, BaseType_t* woken) {
  from_isr(woken);
  return start(t);
}
BaseType_t xTimerStopFromISR(TimerHandle_t t, BaseType_t* woken) {
  from_isr(woken);
  return stop(t);
}
BaseType_t xTimerChangePeriodFromISR(TimerHandle_t t, TickType_t period, BaseType_t* woken) {
  from_isr(woken);
  return change_period(t, period);
}

BaseType_t xTimerIsTimerActive(TimerHandle_t t) {
  return t != nullptr && as_timer(t)->active ? pdTRUE : pdFALSE;
}
void* pvTimerGetTimerID(const TimerHandle_t t) { return t ? as_timer(t)->id : nullptr; }
void vTimerSetTimerID(TimerHandle_t t, void* id) {
  if (t) as_timer(t)->id = id;
}
const char* pcTimerGetName(TimerHandle_t t) { return t ? as_timer(t)->name.c_str() : nullptr; }
TickType_t xTimerGetPeriod(TimerHandle_t t) { return t ? as_timer(t)->period_ticks : 0; }
TickType_t xTimerGetExpiryTime(TimerHandle_t t) { return t ? as_timer(t)->expiry_tick : 0; }
void vTimerSetReloadMode(TimerHandle_t t, const UBaseType_t auto_reload) {
  if (t) as_timer(t)->auto_reload = auto_reload != 0;
}
UBaseType_t uxTimerGetReloadMode(TimerHandle_t t) {
  return t != nullptr && as_timer(t)->auto_reload ? 1 : 0;
}

}  // extern "C"
