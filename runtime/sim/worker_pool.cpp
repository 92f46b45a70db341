#include "runtime/sim/worker_pool.h"

#include <mutex>
#include <stdexcept>
#include <utility>

namespace crazysim::rt {

namespace {

constexpr std::uint32_t round_of(std::uint64_t w) { return static_cast<std::uint32_t>(w >> 32); }
constexpr int count_of(std::uint64_t w) { return static_cast<int>((w >> 16) & 0xffff); }
constexpr int next_of(std::uint64_t w) { return static_cast<int>(w & 0xffff); }

// Spins this many times (a few microseconds) before sleeping.
constexpr int kSpins = 2000;

}  // namespace

// A sleeper counts itself, then checks ready() under the mutex; a waker changes the state,
// then reads the count (both sequentially consistent): either the waker sees the sleeper
// and notifies under the mutex (after the sleeper waits, since it holds the mutex while it
// checks), or the sleeper's check sees the change. No wake-up is lost.
template <class Ready>
void WorkerPool::wait_until(Ready ready) {
  for (int spins = 0; spins < kSpins; ++spins)
    if (ready()) return;
  std::unique_lock<std::mutex> lock(sleep_mutex_);
  sleepers_.fetch_add(1);
  std::atomic_thread_fence(std::memory_order_seq_cst);  // the count before the check
  while (!ready()) wake_.wait(lock);
  sleepers_.fetch_sub(1);
}

void WorkerPool::wake() {
  std::atomic_thread_fence(std::memory_order_seq_cst);  // the change before the count
  if (sleepers_.load() == 0) return;
  std::lock_guard<std::mutex> lock(sleep_mutex_);
  wake_.notify_all();
}

WorkerPool::WorkerPool(int threads) : threads_(threads > 1 ? threads : 1) {
  for (int k = 1; k < threads_; ++k) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true, std::memory_order_release);
  // A new round with no task wakes every worker, which then sees stop_.
  const std::uint64_t w = claim_.load(std::memory_order_relaxed);
  claim_.store((static_cast<std::uint64_t>(round_of(w) + 1) << 32));
  wake();
  for (auto& t : workers_) t.join();
}

int WorkerPool::drain(std::uint32_t round) {
  int ran = 0;
  std::uint64_t w = claim_.load(std::memory_order_acquire);
  for (;;) {
    if (round_of(w) != round || next_of(w) >= count_of(w)) return ran;
    // Success means index next_of(w) of this round is ours; the caller cannot start
    // another round (and rewrite task_) before we report it done.
    if (!claim_.compare_exchange_weak(w, w + 1, std::memory_order_acq_rel,
                                      std::memory_order_acquire))
      continue;
    try {
      (*task_)(next_of(w));
    } catch (...) {
      // Kept for the caller, which rethrows once every task of the round has ended: a
      // worker must not die, nor the caller leave while others still run `task`.
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
    if (done_.fetch_add(1) + 1 == count_of(w)) wake();  // the caller may sleep on it
    ++ran;
    w = claim_.load(std::memory_order_acquire);
  }
}

void WorkerPool::run(int count, const std::function<void(int)>& task) {
  if (count > kMaxTasks) throw std::length_error("WorkerPool::run: too many tasks");
  if (threads_ == 1 || count <= 1) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  task_ = &task;
  done_.store(0, std::memory_order_relaxed);
  const std::uint32_t round = round_of(claim_.load(std::memory_order_relaxed)) + 1;
  // The release store publishes task_ and done_ = 0 with the round.
  claim_.store((static_cast<std::uint64_t>(round) << 32) |
               (static_cast<std::uint64_t>(count) << 16));
  wake();
  drain(round);
  wait_until([&] { return done_.load(std::memory_order_acquire) == count; });
  if (error_) {
    std::exception_ptr e;
    std::swap(e, error_);
    std::rethrow_exception(e);
  }
}

void WorkerPool::work() {
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t round;
    wait_until([&] { return (round = round_of(claim_.load(std::memory_order_acquire))) != seen; });
    seen = round;
    if (stop_.load(std::memory_order_acquire)) return;
    drain(round);
  }
}

}  // namespace crazysim::rt
