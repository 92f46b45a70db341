// Tells AddressSanitizer about each switch between a thread's stack and an app task's
// (the tasks are coroutines, runtime/apps/app_tasks.h), so that it knows which stack runs:
// without it ASan takes a task's stack for a stray region and reports false errors (or
// fails to free its fake stacks). Compiles to nothing without the sanitizer.
#pragma once

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define CRAZYSIM_ASAN_FIBERS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CRAZYSIM_ASAN_FIBERS 1
#endif
#endif

#if defined(CRAZYSIM_ASAN_FIBERS)
#include <sanitizer/common_interface_defs.h>
#endif

namespace crazysim::rt::apps {

// Before switching to the stack [bottom, bottom + size). `fake_stack` keeps the leaving
// stack's ASan state for its return; nullptr when the leaving coroutine never runs again.
inline void fiber_switch_start(void** fake_stack, const void* bottom, std::size_t size) {
#if defined(CRAZYSIM_ASAN_FIBERS)
  __sanitizer_start_switch_fiber(fake_stack, bottom, size);
#else
  (void)fake_stack, (void)bottom, (void)size;
#endif
}

// First thing on the stack switched to: `fake_stack` is what its fiber_switch_start saved
// (nullptr on a first entry); the stack left is stored in *from_bottom, *from_size.
inline void fiber_switch_finish(void* fake_stack, const void** from_bottom,
                                std::size_t* from_size) {
#if defined(CRAZYSIM_ASAN_FIBERS)
  __sanitizer_finish_switch_fiber(fake_stack, from_bottom, from_size);
#else
  (void)fake_stack, (void)from_bottom, (void)from_size;
#endif
}

}  // namespace crazysim::rt::apps
