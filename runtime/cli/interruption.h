// SIGINT and SIGTERM during a suite (Ctrl-C, a CI job's timeout): the first one asks the
// suite to stop (no run starts any more, the running ones are abandoned at their next
// 100 ms of simulated time) so that every report is still written, marked incomplete. A
// second signal a second or more after the first ends the process at once (the default
// action, no report); one sooner is the same request delivered twice (a CI runner signals
// the whole process group, `timeout` the child and then its group) and changes nothing.
#pragma once

#include <atomic>

namespace crazysim::cli {

// Installs the handlers for as long as it lives (restoring the previous ones after).
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // Set by the first signal: stop starting runs, abandon the running ones.
  static const std::atomic<bool>& stop_flag();
  // The signal that stopped the suite (SIGINT, SIGTERM), 0 while none.
  static int signal_number();
};

// "SIGINT", "SIGTERM", "signal N".
const char* signal_name(int signo);

// The exit code of a suite a signal stopped: 128 + the signal's number (130 for SIGINT,
// 143 for SIGTERM), as a shell reports a process the signal ended.
int interrupted_exit_code(int signo);

}  // namespace crazysim::cli
