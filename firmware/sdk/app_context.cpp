#include "firmware/sdk/app_context.h"

#include "firmware/crtp/console.h"
#include "firmware/stack.h"

namespace crazysim::fw::sdk {

namespace {
thread_local AppContext* t_current = nullptr;
}

// Never inlined: an app task suspended in vTaskDelay may resume on another worker thread
// (runtime/sim/worker_pool.h), so every read must find this thread's variable afresh
// instead of an address a caller computed before the switch.
[[gnu::noinline]] AppContext* current() { return t_current; }
[[gnu::noinline]] void set_current(AppContext* context) { t_current = context; }

void console_flush(AppContext& c) {
  if (c.console_pending.empty() || c.stack == nullptr) return;
  const std::size_t before = c.stack->outbox.size();
  Console::print(c.console_pending.c_str(), c.stack->outbox);
  c.stack->count_sent(before);
  c.console_pending.clear();
}

}  // namespace crazysim::fw::sdk
