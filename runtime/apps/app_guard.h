// Faults in app code become errors, not crashes: every call into an app runs under a guard
// that catches SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT raised on its thread, and a
// watchdog thread that interrupts a call that has not returned (or yielded) for
// kRunawayLimit of wall time. Either way the call unwinds to the guard with what happened
// and where (the frames' return addresses); the caller ends the run with that message.
#pragma once

#include <csetjmp>
#include <cstdint>
#include <string>

namespace crazysim::rt::apps {

// Wall time a call into an app may run without returning or yielding.
constexpr double kRunawayLimit_s = 2.0;

struct Fault {
  int signal = 0;              // 0: none
  bool runaway = false;        // stopped by the watchdog
  std::uintptr_t address = 0;  // si_addr of a memory fault
  static constexpr int kMaxFrames = 24;
  void* frames[kMaxFrames] = {};
  int frame_count = 0;
  // Not a signal: the app called one of the C library's ways out (exit, _exit, _Exit,
  // quick_exit, abort) or an allocation failed (malloc, calloc, realloc), through
  // stop_app(); `stop_value` is the exit status or the bytes asked for.
  const char* stop_call = nullptr;
  unsigned long long stop_value = 0;
  bool stopped() const { return stop_call != nullptr; }
  bool allocation_failure() const;
  // "segmentation fault (address 0x10)", "abort", "runaway: ...", "called exit(0)",
  // "allocation failure: malloc of 1099511627776 bytes"
  std::string what() const;
};

// One guarded call. Use through guarded_call(); the frame must stay on the stack of the
// thread that makes the call.
struct GuardFrame {
  sigjmp_buf jump;
  Fault fault;
  GuardFrame* previous = nullptr;
};

namespace detail {
void enter(GuardFrame* f);  // installs handlers (once), arms the watchdog for this thread
void leave(GuardFrame* f);
}  // namespace detail

// Runs `fn()` under a guard. Returns false, with `*fault` filled, when it faulted. `fn`
// must not own anything that needs destruction (it is abandoned on a fault).
template <class Fn>
bool guarded_call(Fn&& fn, Fault* fault) {
  GuardFrame frame;
  if (sigsetjmp(frame.jump, 0) == 0) {
    detail::enter(&frame);
    fn();
    detail::leave(&frame);
    return true;
  }
  detail::leave(&frame);
  *fault = frame.fault;
  return false;
}

// Unwinds the guarded call running on this thread with a stop: `call` (a string literal)
// and `value` as in Fault. Returns only when no guarded call runs on this thread.
void stop_app(const char* call, unsigned long long value);

// Marks progress of the guarded code of this thread (a task yielded): the watchdog
// restarts its count.
void guard_progress();

}  // namespace crazysim::rt::apps
