// A fixed set of worker threads that run the tasks of one tick (the fleet's
// partitions) and wait for all of them. Spins briefly instead of sleeping, since a
// tick lasts microseconds; the caller's thread takes part in the work.
#pragma once

#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace crazysim::rt {

class WorkerPool {
 public:
  // threads = total threads including the caller's; 1 = run everything inline.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }

  // Runs task(i) for i in [0, count), in any order and on any thread; returns when all ran.
  void run(int count, const std::function<void(int)>& task);

 private:
  // Thread k (0 = the caller) runs tasks k, k + T, k + 2T, ...: a static share,
  // so no index is shared between generations.
  void work(int k);

  struct alignas(64) Slot {
    std::atomic<unsigned> done_generation{0};
  };
  const int threads_;  // fixed before any worker starts
  std::vector<std::thread> workers_;
  std::vector<Slot> slots_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0;
  std::atomic<unsigned> generation_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace crazysim::rt
