// What the C SDK's functions act on: the drone whose app is running. Every SDK call of an
// app (vTaskDelay, paramSetInt, commanderSetSetpoint...) goes to the `current()` context,
// which the host sets before it calls into that drone's copy of the app (a thread-local:
// drones on other worker threads are unaffected).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {
class Stack;
}

namespace crazysim::fw::sdk {

// The drone's task scheduler (runtime/apps), reached from vTaskDelay and xTaskCreate.
class TaskHost {
 public:
  virtual ~TaskHost() = default;
  // Suspends the calling task until tick `wake_tick` (ms since boot).
  virtual void delay_until(std::uint32_t wake_tick) = 0;
  // True when called from a task (appMain or one it created), false from the stabilizer.
  virtual bool in_task() const = 0;
  // A further task, started on the next tick: its number (0 = the first created), or -1
  // when no more can be created.
  virtual int create_task(void (*fn)(void*), void* arg, const char* name) = 0;
  // Ends the calling task (vTaskDelete(NULL)); does not return.
  virtual void end_task() = 0;
  // The calling task's number, or -1 outside a task.
  virtual int running_task() const = 0;
  // Task `task`'s name and the bytes of its stack it has never touched (-1: no such task).
  virtual const char* task_name(int task) const = 0;
  virtual long stack_never_used_bytes(int task) const = 0;
};

// A FreeRTOS queue of the drone's app (queue.h; semaphores are queues of empty items).
struct SdkQueue {
  std::size_t length = 0;     // items it holds at most
  std::size_t item_size = 0;  // bytes per item (0: a semaphore)
  std::deque<std::vector<unsigned char>> items;
  // A recursive mutex's holder (a task number, -1 free) and how often it took it.
  int holder = -1;
  unsigned depth = 0;
};

// A FreeRTOS software timer (timers.h): its callback runs in the timer service task.
struct SdkTimer {
  std::string name;
  std::uint32_t period_ticks = 1;
  bool auto_reload = false;
  void* id = nullptr;
  void (*callback)(void*) = nullptr;  // called with the timer's handle
  bool active = false;
  std::uint32_t expiry_tick = 0;  // when active
};

// A FreeRTOS event group (event_groups.h). A task blocked in xEventGroupWaitBits is a
// waiter that xEventGroupSetBits releases, as the kernel does, before any bit is cleared.
struct SdkEventGroup {
  struct Waiter {
    std::uint32_t bits = 0;
    bool all = false, clear = false;
    bool released = false, group_deleted = false;
    std::uint32_t value = 0;  // the group's bits when released
  };
  std::uint32_t bits = 0;
  std::vector<Waiter*> waiters;  // on the blocked tasks' stacks
};

struct AppContext {
  Stack* stack = nullptr;
  TaskHost* tasks = nullptr;  // null: vTaskDelay is refused (no task machinery)
  std::string drone;          // for messages

  // Console characters not yet sent (the firmware sends at a newline or 30 bytes).
  std::string console_pending;

  // The app's queues and semaphores, freed with the app (vQueueDelete frees one early).
  std::vector<std::unique_ptr<SdkQueue>> queues;
  std::vector<std::unique_ptr<SdkTimer>> timers;
  int timer_task = -1;  // the timer service task, created with the first timer
  std::vector<std::unique_ptr<SdkEventGroup>> event_groups;

  // Stops the app for good from inside an app call (runtime/apps sets it): `call` is the
  // app's exit, _exit, _Exit, quick_exit, abort, or a failed malloc, calloc or realloc,
  // `value` its status or the bytes asked for. Does not return when called under the guard
  // of a call into the app.
  void (*stop)(const char* call, unsigned long long value) = nullptr;

  // A call the SDK cannot honour in this context (vTaskDelay from a controller...): the
  // host turns it into the run's error after the call returns.
  std::string misuse;
};

// The context of the app code running on this thread, or null.
AppContext* current();
void set_current(AppContext* context);

// Sets the current context for a scope.
class ScopedContext {
 public:
  explicit ScopedContext(AppContext* c) : previous_(current()) { set_current(c); }
  ~ScopedContext() { set_current(previous_); }
  ScopedContext(const ScopedContext&) = delete;
  ScopedContext& operator=(const ScopedContext&) = delete;

 private:
  AppContext* previous_;
};

// Writes the pending console text as console packets into the drone's outbox.
void console_flush(AppContext& c);

}  // namespace crazysim::fw::sdk
