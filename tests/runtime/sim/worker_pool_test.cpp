#include "runtime/sim/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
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

}  // namespace
}  // namespace crazysim::rt
