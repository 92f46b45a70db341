#include "runtime/serve/realtime_pacer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace crazysim::rt {
namespace {

TEST(RealtimePacer, RunsAtTheGivenSpeed) {
  const auto t0 = std::chrono::steady_clock::now();
  RealtimePacer pacer(4.0);
  for (dsl::SimTime t = 0; t <= 200000; t += 1000) pacer.wait_until(t);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(wall, 0.05);  // 0.2 s simulated at 4x
  EXPECT_LT(wall, 0.5);
  EXPECT_NEAR(pacer.real_time_factor(200000), 4.0, 1.0);
  EXPECT_LT(pacer.lag_s(200000), 0.05);
  EXPECT_GT(pacer.lag_s(0), 0.04);  // simulated time 0 is long past
}

TEST(RealtimePacer, TheFirstWaitSetsTheClock) {
  RealtimePacer pacer(1.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // slow set-up
  const auto t0 = std::chrono::steady_clock::now();
  pacer.wait_until(0);
  pacer.wait_until(30000);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(wall, 0.029);  // not rushed to make up for the set-up
}

}  // namespace
}  // namespace crazysim::rt
