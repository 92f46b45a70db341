#include "runtime/sim/worker_pool.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace crazysim::rt {
namespace {

TEST(WorkerPool, RunsEveryTaskExactlyOnceAcrossManyRounds) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    std::vector<std::atomic<int>> hits(7);
    for (int round = 0; round < 2000; ++round) {
      int count = 1 + round % 7;
      pool.run(count, [&](int i) { hits[i].fetch_add(1); });
    }
    int total = 0;
    for (auto& h : hits) total += h.load();
    int expected = 0;
    for (int round = 0; round < 2000; ++round) expected += 1 + round % 7;
    EXPECT_EQ(total, expected) << threads << " threads";
  }
}

// A thread held up inside one task (as by the OS descheduling it) must not hold back the
// rest: the other thread claims them. With a fixed share per thread this round never ends.
TEST(WorkerPool, AHeldThreadDelaysOnlyTheTaskItHolds) {
  WorkerPool pool(2);
  for (int round = 0; round < 200; ++round) {
    std::atomic<int> finished{0};
    std::atomic<bool> gave_up{false};
    pool.run(6, [&](int i) {
      if (i == 0) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (finished.load() < 5) {
          if (std::chrono::steady_clock::now() > deadline) {
            gave_up = true;
            return;
          }
          std::this_thread::yield();
        }
      } else {
        finished.fetch_add(1);
      }
    });
    ASSERT_FALSE(gave_up) << "round " << round << ": tasks 1..5 waited for the thread holding 0";
    ASSERT_EQ(finished.load(), 5);
  }
}

// A task that throws, on whichever thread: the round still ends, every other task runs,
// the caller gets the exception, and the pool keeps working.
TEST(WorkerPool, AThrowingTaskReachesTheCallerAfterTheRound) {
  WorkerPool pool(2);
  for (int round = 0; round < 50; ++round) {
    std::atomic<int> ran{0};
    EXPECT_THROW(pool.run(8,
                          [&](int i) {
                            if (i == round % 8) throw std::runtime_error("task failed");
                            ran.fetch_add(1);
                          }),
                 std::runtime_error);
    EXPECT_EQ(ran.load(), 7);
  }
  std::atomic<int> ran{0};
  pool.run(8, [&](int) { ran.fetch_add(1); });
  EXPECT_EQ(ran.load(), 8);
}

TEST(WorkerPool, RefusesMoreTasksThanTheClaimWordHolds) {
  WorkerPool pool(2);
  EXPECT_THROW(pool.run(WorkerPool::kMaxTasks + 1, [](int) {}), std::length_error);
}

}  // namespace
}  // namespace crazysim::rt

namespace crazysim::rt {
namespace {

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Between ticks the workers sleep: an idle pool of 4 threads (a suite's run between its
// ticks, `serve` waiting for a client) costs no core. Spinning, they took a core each.
TEST(WorkerPool, AnIdlePoolSleepsInsteadOfSpinning) {
  WorkerPool pool(4);
  std::atomic<int> ran{0};
  pool.run(8, [&](int) { ++ran; });  // the workers have run a round, now they wait
  const double before = process_cpu_s();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double used = process_cpu_s() - before;
  EXPECT_LT(used, 0.03) << "3 idle workers used " << used << " s of CPU in 0.3 s";
  pool.run(8, [&](int) { ++ran; });  // and wake for the next round
  EXPECT_EQ(ran.load(), 16);
}

}  // namespace
}  // namespace crazysim::rt
