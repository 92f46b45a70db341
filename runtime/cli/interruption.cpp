#include "runtime/cli/interruption.h"

#include <csignal>
#include <ctime>

namespace crazysim::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<long long> g_first_ns{0};  // CLOCK_MONOTONIC of the first signal
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free &&
                  std::atomic<long long>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

// A second signal within this of the first is the same request (a CI runner signals the
// whole process group, and `timeout` the child and then its group: it arrives twice).
constexpr long long kRepeatNs = 1'000'000'000;

struct sigaction g_old_int, g_old_term;

long long now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe
  return static_cast<long long>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

extern "C" void on_signal(int signo) {
  const long long now = now_ns();
  int none = 0;
  if (g_signal.compare_exchange_strong(none, signo)) {
    g_first_ns.store(now);
    g_stop.store(true);
    return;
  }
  if (now - g_first_ns.load() < kRepeatNs) return;
  // Asked again: end now, as the signal's default action would (no report).
  signal(signo, SIG_DFL);
  raise(signo);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_stop = false;
  g_signal = 0;
  g_first_ns = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>& InterruptGuard::stop_flag() { return g_stop; }

int InterruptGuard::signal_number() { return g_signal.load(); }

const char* signal_name(int signo) {
  switch (signo) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

int interrupted_exit_code(int signo) { return 128 + signo; }

}  // namespace crazysim::cli
