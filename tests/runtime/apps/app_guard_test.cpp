// The guard's alternate signal stack beside one the thread has already (AddressSanitizer
// gives every thread its own, and unmaps whatever is registered when the thread ends).
#include "runtime/apps/app_guard.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <thread>

namespace crazysim::rt::apps {
namespace {

void* alt_stack_now() {
  stack_t s{};
  sigaltstack(nullptr, &s);
  return (s.ss_flags & SS_DISABLE) ? nullptr : s.ss_sp;
}

// Registers an alternate stack of `bytes` for the calling thread; returns it.
void* give_alt_stack(std::size_t bytes) {
  void* mem = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  stack_t s{};
  s.ss_sp = mem;
  s.ss_size = bytes;
  sigaltstack(&s, nullptr);
  return mem;
}

// A store to an unmapped page, not to null (UBSan would stop a null store before it faults);
// the address is read at run time, so the compiler cannot see it.
volatile std::uintptr_t g_nowhere = 16;
void fault_now() { *reinterpret_cast<volatile int*>(g_nowhere) = 1; }

void drop_alt_stack(void* mem, std::size_t bytes) {
  stack_t off{};
  off.ss_flags = SS_DISABLE;
  sigaltstack(&off, nullptr);
  munmap(mem, bytes);
}

// A big enough stack of the thread's own is kept: the fault runs its handler there.
TEST(AppGuard, KeepsTheThreadsOwnAlternateStack) {
  std::thread([] {
    const std::size_t bytes = 256 * 1024;
    void* own = give_alt_stack(bytes);
    Fault fault;
    EXPECT_FALSE(guarded_call(fault_now, &fault));
    EXPECT_EQ(fault.signal, SIGSEGV);
    EXPECT_EQ(alt_stack_now(), own);
    drop_alt_stack(own, bytes);
  }).join();
}

// A small one is replaced while the thread runs guarded calls, and registered again when
// the thread ends, before the guard frees its own (seen by a thread_local made before the
// guard's: destroyed after it).
std::atomic<void*> g_at_exit{nullptr};
struct AtExit {
  void* own = nullptr;
  ~AtExit() {
    g_at_exit = alt_stack_now();
    if (own) drop_alt_stack(own, 8192);
  }
};
thread_local AtExit t_at_exit;

TEST(AppGuard, GivesASmallAlternateStackBackWhenTheThreadEnds) {
  void* own = nullptr;
  std::thread([&] {
    own = give_alt_stack(8192);
    t_at_exit.own = own;  // constructed now, before the guard's thread state
    Fault fault;
    EXPECT_TRUE(guarded_call([] {}, &fault));
    EXPECT_NE(alt_stack_now(), own);
    EXPECT_FALSE(guarded_call(fault_now, &fault));  // handled on the guard's
    EXPECT_EQ(fault.signal, SIGSEGV);
  }).join();
  EXPECT_EQ(g_at_exit.load(), own);
}

}  // namespace
}  // namespace crazysim::rt::apps
