#include "runtime/apps/app_guard.h"

#include <execinfo.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

namespace crazysim::rt::apps {

namespace {

constexpr int kWatchdogSignal = SIGUSR2;
constexpr int kFaultSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
constexpr std::size_t kAltStackBytes = 64 * 1024;

// What the watchdog sees of one thread.
struct ThreadSlot {
  pthread_t thread{};
  std::atomic<bool> active{false};
  std::atomic<std::uint64_t> progress{0};
};

// Never destroyed: the watchdog thread and exiting threads use them until the very end.
struct Slots {
  std::mutex mutex;
  std::vector<ThreadSlot*> list;
};
Slots& slots() {
  static Slots* s = new Slots;
  return *s;
}
std::once_flag g_install_once;

struct ThreadState {
  GuardFrame* frame = nullptr;
  ThreadSlot* slot = nullptr;
  std::vector<char> alt_stack;  // ours, when the thread had none big enough
  stack_t previous_alt{};       // what the thread had before (a sanitizer's, or none)
  ~ThreadState() {
    // The thread's own alternate stack back, before ours is freed: a sanitizer unmaps the
    // one registered when the thread ends, and must find its own.
    if (!alt_stack.empty()) sigaltstack(&previous_alt, nullptr);
    if (slot == nullptr) return;
    std::lock_guard<std::mutex> lock(slots().mutex);
    for (auto& s : slots().list) {
      if (s == slot) s = nullptr;
    }
    delete slot;
  }
};
thread_local ThreadState t_state;

struct sigaction g_previous[NSIG];

void handler(int sig, siginfo_t* info, void* ucontext) {
  GuardFrame* f = t_state.frame;
  if (f == nullptr) {
    if (sig == kWatchdogSignal) return;  // the call returned meanwhile
    // Not app code: the crash is crazysim's own; let it happen as it would have.
    sigaction(sig, &g_previous[sig], nullptr);
    if (sig == SIGABRT) raise(sig);
    return;  // a fault re-executes and now takes the previous action
  }
  f->fault.signal = sig;
  f->fault.runaway = sig == kWatchdogSignal;
  f->fault.address =
      (sig == SIGSEGV || sig == SIGBUS) ? reinterpret_cast<std::uintptr_t>(info->si_addr) : 0;
  f->fault.frame_count = backtrace(f->fault.frames, Fault::kMaxFrames);
  t_state.frame = nullptr;
  if (t_state.slot) t_state.slot->active.store(false, std::memory_order_relaxed);
  siglongjmp(f->jump, 1);
}

void watchdog() {
  const auto period = std::chrono::milliseconds(100);
  const int limit = static_cast<int>(kRunawayLimit_s / 0.1);
  std::vector<std::pair<std::uint64_t, int>> seen;  // last progress, periods unchanged
  for (;;) {
    std::this_thread::sleep_for(period);
    std::lock_guard<std::mutex> lock(slots().mutex);
    seen.resize(slots().list.size(), {0, 0});
    for (std::size_t i = 0; i < slots().list.size(); ++i) {
      ThreadSlot* s = slots().list[i];
      if (s == nullptr || !s->active.load(std::memory_order_relaxed)) {
        seen[i] = {0, 0};
        continue;
      }
      const std::uint64_t p = s->progress.load(std::memory_order_relaxed);
      if (p != seen[i].first) {
        seen[i] = {p, 0};
        continue;
      }
      if (++seen[i].second >= limit) {
        pthread_kill(s->thread, kWatchdogSignal);
        seen[i].second = 0;
      }
    }
  }
}

void install() {
  void* prime[1];
  backtrace(prime, 1);  // loads libgcc's unwinder now, not inside a signal handler
  struct sigaction sa {};
  sa.sa_sigaction = handler;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_NODEFER;
  sigemptyset(&sa.sa_mask);
  for (int sig : kFaultSignals) sigaction(sig, &sa, &g_previous[sig]);
  sigaction(kWatchdogSignal, &sa, &g_previous[kWatchdogSignal]);
  std::thread(watchdog).detach();
}

void prepare_thread() {
  if (t_state.slot != nullptr) return;
  // A stack overflow must still be able to run the handler: on an alternate stack. One the
  // thread has already (AddressSanitizer gives every thread its own) is kept when it is big
  // enough; else ours replaces it until the thread ends (~ThreadState puts it back).
  stack_t current{};
  const bool known = sigaltstack(nullptr, &current) == 0;
  if (!known || (current.ss_flags & SS_DISABLE) != 0 || current.ss_size < kAltStackBytes) {
    t_state.alt_stack.resize(kAltStackBytes);
    stack_t ss{};
    ss.ss_sp = t_state.alt_stack.data();
    ss.ss_size = t_state.alt_stack.size();
    if (sigaltstack(&ss, &t_state.previous_alt) != 0) {
      t_state.alt_stack.clear();  // not registered: nothing to give back
      t_state.alt_stack.shrink_to_fit();
    } else if (!known) {
      t_state.previous_alt = stack_t{};
      t_state.previous_alt.ss_flags = SS_DISABLE;
    }
  }
  auto* slot = new ThreadSlot;
  slot->thread = pthread_self();
  std::lock_guard<std::mutex> lock(slots().mutex);
  slots().list.push_back(slot);
  t_state.slot = slot;
}

const char* signal_text(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "segmentation fault";
    case SIGBUS:
      return "bus error";
    case SIGFPE:
      return "arithmetic exception (SIGFPE)";
    case SIGILL:
      return "illegal instruction";
    case SIGABRT:
      return "abort";
    default:
      return "signal";
  }
}

}  // namespace

bool Fault::allocation_failure() const {
  return stop_call != nullptr &&
         (std::string(stop_call) == "malloc" || std::string(stop_call) == "calloc" ||
          std::string(stop_call) == "realloc");
}

std::string Fault::what() const {
  if (stop_call != nullptr) {
    char buf[96];
    if (allocation_failure())
      std::snprintf(buf, sizeof buf, "allocation failure: %s of %llu bytes", stop_call, stop_value);
    else if (std::string(stop_call) == "abort")
      std::snprintf(buf, sizeof buf, "called abort()");
    else
      std::snprintf(buf, sizeof buf, "called %s(%d)", stop_call, static_cast<int>(stop_value));
    return buf;
  }
  if (runaway) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "runaway: ran %.0f s of wall time without returning or yielding",
                  kRunawayLimit_s);
    return buf;
  }
  std::string s = signal_text(signal);
  if (signal == SIGSEGV || signal == SIGBUS) {
    char buf[48];
    std::snprintf(buf, sizeof buf, " (address 0x%llx)", static_cast<unsigned long long>(address));
    s += buf;
  }
  return s;
}

namespace detail {

void enter(GuardFrame* f) {
  std::call_once(g_install_once, install);
  prepare_thread();
  f->previous = t_state.frame;
  t_state.frame = f;
  t_state.slot->progress.fetch_add(1, std::memory_order_relaxed);
  t_state.slot->active.store(true, std::memory_order_relaxed);
}

void leave(GuardFrame* f) {
  t_state.frame = f->previous;
  if (t_state.slot) {
    t_state.slot->progress.fetch_add(1, std::memory_order_relaxed);
    t_state.slot->active.store(t_state.frame != nullptr, std::memory_order_relaxed);
  }
}

}  // namespace detail

// Never inlined: its frames are the app's (the backtrace finds the call site), and a task
// may call it on another thread than it started on.
[[gnu::noinline]] void stop_app(const char* call, unsigned long long value) {
  GuardFrame* f = t_state.frame;
  if (f == nullptr) return;
  f->fault = Fault{};
  f->fault.stop_call = call;
  f->fault.stop_value = value;
  f->fault.frame_count = backtrace(f->fault.frames, Fault::kMaxFrames);
  t_state.frame = nullptr;
  if (t_state.slot) t_state.slot->active.store(false, std::memory_order_relaxed);
  siglongjmp(f->jump, 1);
}

// Never inlined: called by a task just resumed, maybe on another thread than it left.
[[gnu::noinline]] void guard_progress() {
  if (t_state.slot) t_state.slot->progress.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace crazysim::rt::apps
