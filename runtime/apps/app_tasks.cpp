#include "runtime/apps/app_tasks.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>

#include "runtime/apps/sanitizer_fibers.h"

namespace crazysim::rt::apps {

namespace {
std::size_t page_size() { return static_cast<std::size_t>(sysconf(_SC_PAGESIZE)); }
}  // namespace

TaskScheduler::~TaskScheduler() {
  for (auto& t : tasks_) {
    if (t->stack) munmap(t->stack, kStackBytes + page_size());
  }
}

int TaskScheduler::create_task(void (*fn)(void*), void* arg, const char* name) {
  if (static_cast<int>(tasks_.size()) >= kMaxTasks) return -1;
  auto t = std::make_unique<Task>();
  t->name = name;
  t->fn = fn;
  t->arg = arg;
  const std::size_t guard = page_size();
  void* mem = mmap(nullptr, kStackBytes + guard, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_STACK, -1, 0);
  if (mem == MAP_FAILED) return -1;
  mprotect(mem, guard, PROT_NONE);  // an overflow faults instead of corrupting memory
  t->stack = mem;
  // The top page, which every task touches, is filled with a pattern (as FreeRTOS fills a
  // whole stack), so that a zero a shallow task wrote still counts as used; the pages below
  // stay untouched (zero) until a deeper task reaches them.
  auto* top =
      reinterpret_cast<std::uint64_t*>(static_cast<char*>(mem) + guard + kStackBytes - page_size());
  std::fill(top, top + page_size() / sizeof(std::uint64_t), kStackFill);
  getcontext(&t->context);
  t->context.uc_stack.ss_sp = static_cast<char*>(mem) + guard;
  t->context.uc_stack.ss_size = kStackBytes;
  t->context.uc_link = nullptr;
  const auto self = reinterpret_cast<std::uintptr_t>(this);
  makecontext(&t->context, reinterpret_cast<void (*)()>(&TaskScheduler::trampoline), 2,
              static_cast<unsigned int>(self >> 32), static_cast<unsigned int>(self & 0xffffffffu));
  tasks_.push_back(std::move(t));
  return static_cast<int>(tasks_.size()) - 1;
}

const char* TaskScheduler::task_name(int task) const {
  if (task < 0 || task >= static_cast<int>(tasks_.size())) return nullptr;
  return tasks_[static_cast<std::size_t>(task)]->name.c_str();
}

// The stack grows down from its top: the lowest word that is neither the fill pattern (top
// page) nor zero (the untouched pages below) marks the deepest it has been. Below the top
// page a frame that wrote only zeros there is missed, as FreeRTOS's check misses one that
// wrote its fill pattern.
long TaskScheduler::stack_never_used_bytes(int task) const {
  if (task < 0 || task >= static_cast<int>(tasks_.size())) return -1;
  const Task& t = *tasks_[static_cast<std::size_t>(task)];
  const auto* bottom =
      reinterpret_cast<const std::uint64_t*>(static_cast<const char*>(t.stack) + page_size());
  const std::size_t words = kStackBytes / sizeof(std::uint64_t);
  std::size_t i = 0;
  const std::size_t top_page = words - page_size() / sizeof(std::uint64_t);
  while (i < words && bottom[i] == (i < top_page ? 0 : kStackFill)) ++i;
  return static_cast<long>(i * sizeof(std::uint64_t));
}

void TaskScheduler::trampoline(unsigned int hi, unsigned int lo) {
  auto* s = reinterpret_cast<TaskScheduler*>((static_cast<std::uintptr_t>(hi) << 32) | lo);
  fiber_switch_finish(nullptr, &s->host_bottom_, &s->host_size_);
  Task& t = *s->tasks_[static_cast<std::size_t>(s->running_)];
  t.fn(t.arg);
  // A task that returns ends (the firmware's app task then sleeps forever).
  t.finished = true;
  s->switch_to_host();
}

void TaskScheduler::switch_to_host() {
  Task& t = *tasks_[static_cast<std::size_t>(running_)];
  // A finished task never runs again: its sanitizer state goes with this switch.
  fiber_switch_start(t.finished ? nullptr : &t.fake_stack, host_bottom_, host_size_);
  swapcontext(&t.context, &host_);
  fiber_switch_finish(t.fake_stack, &host_bottom_, &host_size_);
}

void TaskScheduler::delay_until(std::uint32_t wake_tick) {
  if (running_ < 0) return;
  tasks_[static_cast<std::size_t>(running_)]->wake_tick = wake_tick;
  switch_to_host();
  guard_progress();
}

void TaskScheduler::end_task() {
  if (running_ < 0) return;
  tasks_[static_cast<std::size_t>(running_)]->finished = true;
  switch_to_host();
}

int TaskScheduler::live_tasks() const {
  int n = 0;
  for (const auto& t : tasks_) n += t->finished ? 0 : 1;
  return n;
}

bool TaskScheduler::run(std::uint32_t now_tick) {
  fw::sdk::ScopedContext scope(context_);
  // Tasks created during this pass start on the next tick (index bound taken first).
  const std::size_t n = tasks_.size();
  for (std::size_t i = 0; i < n; ++i) {
    Task& t = *tasks_[i];
    if (t.finished || static_cast<std::int32_t>(now_tick - t.wake_tick) < 0) continue;
    if (!t.started) {
      t.started = true;
      t.wake_tick = now_tick;
    }
    running_ = static_cast<int>(i);
    Fault fault;
    const bool ok = guarded_call(
        [&] {
          fiber_switch_start(&host_fake_stack_, static_cast<char*>(t.stack) + page_size(),
                             kStackBytes);
          swapcontext(&host_, &t.context);
          fiber_switch_finish(host_fake_stack_, nullptr, nullptr);
        },
        &fault);
    running_ = -1;
    if (!ok) {
      // The fault's handler jumped from the task's stack back to this one: say so.
      fiber_switch_start(nullptr, host_bottom_, host_size_);
      fiber_switch_finish(host_fake_stack_, nullptr, nullptr);
      t.finished = true;  // its stack is abandoned
      fault_ = fault;
      faulted_task_ = t.name;
      return false;
    }
  }
  return true;
}

}  // namespace crazysim::rt::apps
