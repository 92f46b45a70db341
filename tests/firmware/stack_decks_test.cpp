// The range decks in the built-in stack: the deck params the real drivers register, the
// range.* logs as range.c keeps them (mm, uint16; the Multi-ranger's invalid reading 32767,
// the down-looking VL53L1x's out-of-range 8190), and the Z-ranger's ToF in the estimator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "firmware/crazyflie.h"

namespace crazysim::fw {
namespace {

double log_of(const Crazyflie& cf, const std::string& name) {
  return cf.read_variable(cf.find_variable(name, false));
}

SensorInput at_rest() {
  SensorInput in;
  in.acc_g[2] = 1;
  return in;
}

TEST(StackDecks, TheDeckParamsSayWhatIsMounted) {
  PlatformConfig bare, both;
  both.multiranger = true;
  both.zranger = true;
  Crazyflie none(bare), decks(both);
  for (const char* d : {"deck.bcMultiranger", "deck.bcZRanger2", "deck.bcFlow2"})
    EXPECT_EQ(*none.param(d), 0) << d;
  EXPECT_EQ(*decks.param("deck.bcMultiranger"), 1);
  EXPECT_EQ(*decks.param("deck.bcZRanger2"), 1);
  EXPECT_EQ(*decks.param("deck.bcFlow2"), 0);
  EXPECT_EQ(*decks.param("deck.bcZRanger"), 0);  // the v1 deck (VL53L0x) is another
}

TEST(StackDecks, TheMultirangerLogsItsFiveRangesInMillimetres) {
  PlatformConfig c;
  c.multiranger = true;
  Crazyflie cf(c);
  SensorInput in = at_rest();
  in.ranges_fresh = true;
  const float inf = std::numeric_limits<float>::infinity();
  const float ranges[5] = {1.234f, 0.5f, 2.0f, inf, 3.9f};  // front, back, left, right, up
  for (int i = 0; i < 5; ++i) in.ranges_m[i] = ranges[i];
  cf.tick(in);
  EXPECT_EQ(log_of(cf, "range.front"), 1234);
  EXPECT_EQ(log_of(cf, "range.back"), 500);
  EXPECT_EQ(log_of(cf, "range.left"), 2000);
  EXPECT_EQ(log_of(cf, "range.right"), 32767);  // multiranger.c's invalid reading
  EXPECT_EQ(log_of(cf, "range.up"), 3900);
  // Between rounds the logs keep the last round.
  in.ranges_fresh = false;
  in.ranges_m[0] = 0.1f;
  cf.tick(in);
  EXPECT_EQ(log_of(cf, "range.front"), 1234);
  // Without the deck the logs stay 0, whatever comes in.
  Crazyflie bare{PlatformConfig{}};
  in.ranges_fresh = true;
  bare.tick(in);
  EXPECT_EQ(log_of(bare, "range.front"), 0);
}

TEST(StackDecks, TheZrangerFeedsTheHeightEstimate) {
  PlatformConfig c;
  c.zranger = true;
  Crazyflie cf(c);
  SensorInput in = at_rest();
  // 2 s at rest on a ToF that reads 0.8 m (as if over a ledge): the complementary estimator
  // (the automatic choice: the Z-ranger does not require Kalman) pulls its z to it.
  for (int ms = 0; ms < 2000; ++ms) {
    in.tof_fresh = ms % 25 == 0;
    in.tof_m = 0.8f;
    in.baro_fresh = ms % 20 == 0;
    in.baro_asl_m = 0;
    cf.tick(in);
  }
  EXPECT_EQ(log_of(cf, "range.zrange"), 800);
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 1);  // the automatic choice: complementary
  EXPECT_NEAR(log_of(cf, "stateEstimate.z"), 0.8, 0.05);
  // Out of range: the chip's out-of-range reading, nothing for the estimator.
  in.tof_fresh = true;
  in.tof_m = std::numeric_limits<float>::infinity();
  cf.tick(in);
  EXPECT_EQ(log_of(cf, "range.zrange"), 8190);
}

}  // namespace
}  // namespace crazysim::fw
