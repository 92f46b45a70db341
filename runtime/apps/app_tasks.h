// A drone's FreeRTOS tasks on simulated time: appMain, and the tasks it creates, are
// coroutines (ucontext, each on its own stack) that the drone's tick resumes in creation
// order once their wake-up tick has come. vTaskDelay suspends back to the tick. Nothing
// here reads the wall clock, so the interleaving is the same on any number of threads.
#pragma once

#include <ucontext.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware/sdk/app_context.h"
#include "runtime/apps/app_guard.h"

namespace crazysim::rt::apps {

class TaskScheduler final : public fw::sdk::TaskHost {
 public:
  // Bytes of stack per task (mapped lazily: only the pages a task touches cost memory).
  static constexpr std::size_t kStackBytes = 256 * 1024;
  static constexpr int kMaxTasks = 8;
  // What a task's stack holds where it has never been (FreeRTOS fills with 0xa5 bytes).
  static constexpr std::uint64_t kStackFill = 0xa5a5a5a5a5a5a5a5ull;

  explicit TaskScheduler(fw::sdk::AppContext* context) : context_(context) {}
  ~TaskScheduler() override;
  TaskScheduler(const TaskScheduler&) = delete;
  TaskScheduler& operator=(const TaskScheduler&) = delete;

  // Adds a task that starts at the next run(); its number, or -1 past kMaxTasks.
  int create_task(void (*fn)(void*), void* arg, const char* name) override;

  // Resumes every task whose wake-up tick <= `now_tick`, each until it delays or ends.
  // Returns false when one faulted: `fault` and `faulted_task` say which and how.
  bool run(std::uint32_t now_tick);

  void delay_until(std::uint32_t wake_tick) override;
  bool in_task() const override { return running_ >= 0; }
  void end_task() override;
  int running_task() const override { return running_; }
  const char* task_name(int task) const override;
  long stack_never_used_bytes(int task) const override;

  const Fault& fault() const { return fault_; }
  const std::string& faulted_task() const { return faulted_task_; }
  int live_tasks() const;

 private:
  struct Task {
    std::string name;
    void (*fn)(void*) = nullptr;
    void* arg = nullptr;
    ucontext_t context{};
    void* stack = nullptr;  // mmap'd, with a guard page below
    std::uint32_t wake_tick = 0;
    bool started = false, finished = false;
    void* fake_stack = nullptr;  // its AddressSanitizer state while switched out
  };
  static void trampoline(unsigned int hi, unsigned int lo);
  void switch_to_host();

  fw::sdk::AppContext* context_;
  std::vector<std::unique_ptr<Task>> tasks_;
  ucontext_t host_{};
  // The stack of the thread resuming the tasks, as AddressSanitizer is told of each
  // switch (runtime/apps/sanitizer_fibers.h); it may be another thread at every run().
  void* host_fake_stack_ = nullptr;
  const void* host_bottom_ = nullptr;
  std::size_t host_size_ = 0;
  int running_ = -1;
  Fault fault_;
  std::string faulted_task_;
};

}  // namespace crazysim::rt::apps
