// The host side of an app's exit, _exit, _Exit, quick_exit and abort, and of its allocations
// (firmware/sdk/src/crazysim_app_glue.c binds the app's calls here): the call stops that
// drone's app through its context's stop hook (runtime/apps: it unwinds to the guard of the
// call into the app). Without a context or a guard there is no app to stop: the process
// aborts rather than exit quietly, so an exit(0) can never pass for a finished run.
#include <cstdlib>

#include "firmware/sdk/app_context.h"

namespace {

[[noreturn]] void stop(const char* call, unsigned long long value) {
  crazysim::fw::sdk::AppContext* c = crazysim::fw::sdk::current();
  if (c != nullptr && c->stop != nullptr) c->stop(call, value);  // returns only unguarded
  std::abort();
}

}  // namespace

extern "C" {

[[noreturn]] void crazysim_app_stop(const char* call, unsigned long long value) {
  stop(call, value);
}

// malloc, calloc and realloc of the C library; a request it cannot meet stops the app as
// the real firmware's vApplicationMallocFailedHook stops the drone (a size of 0 is no
// failure, whatever the library returns for it).
void* crazysim_app_malloc(std::size_t size) {
  void* p = std::malloc(size);
  if (p == nullptr && size != 0) stop("malloc", size);
  return p;
}

void* crazysim_app_calloc(std::size_t count, std::size_t size) {
  void* p = std::calloc(count, size);
  if (p == nullptr && count != 0 && size != 0) {
    const std::size_t total = size != 0 && count > static_cast<std::size_t>(-1) / size
                                  ? static_cast<std::size_t>(-1)
                                  : count * size;
    stop("calloc", total);
  }
  return p;
}

void* crazysim_app_realloc(void* ptr, std::size_t size) {
  void* p = std::realloc(ptr, size);
  if (p == nullptr && size != 0) stop("realloc", size);
  return p;
}

}  // extern "C"
