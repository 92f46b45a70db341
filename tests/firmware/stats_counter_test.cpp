// The rate counter behind the firmware's rate logs (statsCnt.c): events per second over a
// window of the drone's clock.
#include "firmware/stats_counter.h"

#include <gtest/gtest.h>

namespace crazysim::fw {
namespace {

TEST(RateCounter, ReadsTheEventRateAfterEachWindow) {
  RateCounter c{1000};
  // 100 events a second (one every 10 ms), read every millisecond (as by a
  // 1 ms log block).
  for (std::uint32_t ms = 0; ms <= 1000; ++ms) {
    if (ms % 10 == 0) c.event();
    EXPECT_FALSE(c.update(ms)) << ms;  // the first window is not over before 1000 ms
    EXPECT_EQ(c.rate(), 0.0f);
  }
  c.event();  // ms 1001 is not a multiple of 10, but one more event makes the count exact
  ASSERT_TRUE(c.update(1001));
  EXPECT_NEAR(c.rate(), 102.0f / 1.001f, 1e-3f);  // 102 events over 1001 ms
  // The next window starts where this one ended: 200 events a second for 2 s.
  for (std::uint32_t ms = 1002; ms <= 3002; ++ms) {
    if (ms % 5 == 0) c.event();
    c.update(ms);
  }
  EXPECT_NEAR(c.rate(), 200.0f, 0.5f);
  // Silence: the next window reads 0.
  for (std::uint32_t ms = 3003; ms <= 4100; ++ms) c.update(ms);
  EXPECT_EQ(c.rate(), 0.0f);
}

TEST(RateCounter, RateIsOverTheTimeSinceTheLastOne) {
  // Updated seldom (as a log block reading it every 1.5 s): the window is the time since
  // the last rate, not the interval.
  RateCounter c{1000};
  c.events(300);
  ASSERT_TRUE(c.update(1500));
  EXPECT_FLOAT_EQ(c.rate(), 200.0f);
  c.events(50);
  EXPECT_FALSE(c.update(2500));  // exactly the interval: not yet over
  ASSERT_TRUE(c.update(2501));
  EXPECT_NEAR(c.rate(), 50.0f / 1.001f, 1e-3f);
  EXPECT_EQ(c.count(), 350u);
  EXPECT_EQ(*c.rate_ptr(), c.rate());
}

TEST(RateCounter, FirstWindowCanBeShorter) {
  // crtp.c takes its first rates at the first event after boot.
  RateCounter c{500, 0};
  c.event();
  ASSERT_TRUE(c.update(4));
  EXPECT_FLOAT_EQ(c.rate(), 250.0f);  // 1 event over 4 ms
  c.event();
  EXPECT_FALSE(c.update(504));
  EXPECT_TRUE(c.update(505));
}

}  // namespace
}  // namespace crazysim::fw
