#include "runtime/sim/worker_pool.h"

namespace crazysim::rt {

WorkerPool::WorkerPool(int threads) : threads_(threads > 1 ? threads : 1), slots_(threads_) {
  for (int k = 1; k < threads_; ++k) workers_.emplace_back([this, k] { work(k); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  for (auto& w : workers_) w.join();
}

void WorkerPool::run(int count, const std::function<void(int)>& task) {
  const int t = threads();
  if (t == 1 || count <= 1) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  task_ = &task;
  count_ = count;
  // The release increment publishes task_ and count_ to the workers.
  const unsigned g = generation_.fetch_add(1, std::memory_order_acq_rel) + 1;
  for (int i = 0; i < count; i += t) task(i);
  for (int k = 1; k < t; ++k) {
    int spins = 0;
    while (slots_[k].done_generation.load(std::memory_order_acquire) != g) {
      if (++spins > 4000) std::this_thread::yield();
    }
  }
}

void WorkerPool::work(int k) {
  const int t = threads();
  unsigned seen = 0;
  for (;;) {
    unsigned g;
    int spins = 0;
    while ((g = generation_.load(std::memory_order_acquire)) == seen) {
      if (++spins > 4000) std::this_thread::yield();
    }
    seen = g;
    if (stop_.load(std::memory_order_acquire)) return;
    for (int i = k; i < count_; i += t) (*task_)(i);
    slots_[k].done_generation.store(g, std::memory_order_release);
  }
}

}  // namespace crazysim::rt
