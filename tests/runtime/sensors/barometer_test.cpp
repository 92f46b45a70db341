#include "runtime/sensors/barometer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::rt {
namespace {

TEST(Barometer, FiftyHertzTrueHeightWithoutNoise) {
  Barometer b(false, 1, 0);
  DroneTruth t;
  t.position_m = {0, 0, 1.25};
  fw::SensorInput in;
  int fresh = 0;
  for (std::uint64_t tick = 0; tick < 1000; ++tick) {
    b.sample(tick, t, in);
    if (in.baro_fresh) {
      ++fresh;
      EXPECT_FLOAT_EQ(in.baro_asl_m, 1.25f);
    }
  }
  EXPECT_EQ(fresh, 50);
}

TEST(Barometer, NoiseAroundAnOffset) {
  Barometer b(true, 9, 2);
  DroneTruth t;
  fw::SensorInput in;
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    b.sample(static_cast<std::uint64_t>(k) * 20, t, in);
    sum += in.baro_asl_m;
    sum2 += in.baro_asl_m * in.baro_asl_m;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LE(std::abs(mean), 0.11);
  EXPECT_NEAR(sd, 0.04, 0.004);
}

}  // namespace
}  // namespace crazysim::rt
