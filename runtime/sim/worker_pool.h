// A fixed set of worker threads that run the tasks of one tick (the fleet's
// partitions) and wait for all of them. A waiting thread spins for a few microseconds
// (a tick lasts tens of them), then sleeps until woken: an idle pool, or one whose other
// threads a shared machine has descheduled, does not burn a core. The caller's thread
// takes part in the work.
//
// Tasks are claimed, not assigned: whichever thread is running takes the next
// unclaimed task, so a worker the OS has descheduled (the other core busy with a
// compile) delays the tick by at most the one task it holds, never by a fixed share.
// A task may therefore run on a different thread from one round to the next; what it
// runs must not keep a thread-local's address across rounds (docs/architecture.md).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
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

  // Most tasks one run() takes (the claim word's field width).
  static constexpr int kMaxTasks = 0xffff;

  // Runs task(i) for i in [0, count), in any order and on any thread; returns when all ran.
  // count must not exceed kMaxTasks. If tasks throw, the first exception is rethrown here
  // once every task of the round has ended.
  void run(int count, const std::function<void(int)>& task);

 private:
  void work();
  // Claims and runs tasks of round `round` until none is left; returns how many it ran.
  int drain(std::uint32_t round);
  // Spins briefly until ready(), then sleeps on wake_ until a wake() after it holds.
  template <class Ready>
  void wait_until(Ready ready);
  void wake();  // after a change a sleeper may wait for (a new round, a round done)

  const int threads_;  // fixed before any worker starts
  std::vector<std::thread> workers_;
  const std::function<void(int)>* task_ = nullptr;  // written only between rounds
  // round (32 bits) | count (16 bits) | next unclaimed index (16 bits): one word, so a
  // claim by a thread that saw an earlier round fails instead of taking a task of this one.
  alignas(64) std::atomic<std::uint64_t> claim_{0};
  alignas(64) std::atomic<int> done_{0};  // tasks of the current round finished
  std::atomic<bool> stop_{false};
  std::mutex sleep_mutex_;
  std::condition_variable wake_;
  std::atomic<int> sleepers_{0};  // threads in wait_until's sleep (seq_cst: see wake())
  std::mutex error_mutex_;
  std::exception_ptr error_;  // the round's first exception, read by the caller after it
};

}  // namespace crazysim::rt
