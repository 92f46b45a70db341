#include "runtime/serve/realtime_pacer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace crazysim::rt {
namespace {

// A pacer is never faster than its speed, whatever the load: that bound is exact. It must
// not pace at a lower speed either: 1 s simulated at 4x takes 0.25 s, at 1x it would take
// 1 s; the upper bound leaves 0.35 s for a loaded machine's late wake-ups.
TEST(RealtimePacer, RunsAtTheGivenSpeed) {
  const auto t0 = std::chrono::steady_clock::now();
  RealtimePacer pacer(4.0);
  for (dsl::SimTime t = 0; t <= 1000000; t += 1000) pacer.wait_until(t);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(wall, 0.25);
  EXPECT_LT(wall, 0.6);
  EXPECT_LE(pacer.real_time_factor(1000000), 4.0 * 1.01);
  EXPECT_GT(pacer.real_time_factor(1000000), 1.0 / 0.6);
  EXPECT_GT(pacer.lag_s(0), 0.2);  // simulated time 0 is long past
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

// The largest lag is kept with its simulated time, however the run ends: a slow moment
// that the run caught up with is still reported (only a lower bound on wall time: a loaded
// machine sleeps longer, never shorter).
TEST(RealtimePacer, KeepsTheLargestLagAndWhenItWas) {
  RealtimePacer pacer(1.0);
  pacer.wait_until(0);
  EXPECT_LT(pacer.observe(0), 0.02);
  std::this_thread::sleep_for(std::chrono::milliseconds(40));  // a slow tick
  const double lag = pacer.observe(1000);
  EXPECT_GE(lag, 0.035);
  EXPECT_EQ(pacer.max_lag_s(), lag);
  EXPECT_DOUBLE_EQ(pacer.max_lag_at_s(), 0.001);
  pacer.observe(1000000);  // 1 s on: on time again, the largest stays
  EXPECT_EQ(pacer.max_lag_s(), lag);
  EXPECT_DOUBLE_EQ(pacer.max_lag_at_s(), 0.001);
}

// 1e-300x made the wall time of the first millisecond overflow the clock (undefined
// behaviour: it ran flat out); `serve --speed` refuses such speeds, the pacer clamps them.
TEST(RealtimePacer, KeepsItsSpeedInRange) {
  EXPECT_EQ(RealtimePacer(1e-300).speed(), kMinSpeed);
  EXPECT_EQ(RealtimePacer(0).speed(), kMinSpeed);
  EXPECT_EQ(RealtimePacer(-2).speed(), kMinSpeed);
  EXPECT_EQ(RealtimePacer(1e300).speed(), kMaxSpeed);
  EXPECT_EQ(RealtimePacer(std::numeric_limits<double>::infinity()).speed(), kMaxSpeed);
  EXPECT_EQ(RealtimePacer(std::nan("")).speed(), 1.0);
  EXPECT_EQ(RealtimePacer(2.5).speed(), 2.5);
  // The longest scenario at the slowest speed still fits the clock.
  EXPECT_LT(1e6 / kMinSpeed,
            static_cast<double>(std::chrono::steady_clock::duration::max().count()) *
                std::chrono::steady_clock::period::num / std::chrono::steady_clock::period::den);
}

}  // namespace
}  // namespace crazysim::rt
