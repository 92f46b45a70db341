#include "runtime/sensors/imu.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::rt {
namespace {

TEST(Imu, ExactWithoutNoise) {
  DroneTruth t;
  t.specific_force_body_mps2 = {0.981, 0, 9.81};
  t.omega_body_rps = {0.1, -0.2, 0.3};
  Imu imu(false, 7, 0);
  fw::SensorInput in;
  imu.sample(t, in);
  EXPECT_NEAR(in.acc_g[0], 0.1, 1e-6);
  EXPECT_NEAR(in.acc_g[2], 1.0, 1e-6);
  EXPECT_NEAR(in.gyro_dps[0], 0.1 * 180 / M_PI, 1e-4);
  EXPECT_NEAR(in.gyro_dps[1], -0.2 * 180 / M_PI, 1e-4);
}

TEST(Imu, NoiseHasTheDensityAndIsDeterministic) {
  DroneTruth t;
  t.specific_force_body_mps2 = {0, 0, 9.81};
  Imu a(true, 7, 3), b(true, 7, 3), c(true, 7, 4);
  const int n = 20000;
  double sum = 0, sum2 = 0, gsum = 0, gsum2 = 0;
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    fw::SensorInput x, y, z;
    a.sample(t, x);
    b.sample(t, y);
    c.sample(t, z);
    ASSERT_EQ(x.acc_g[2], y.acc_g[2]);
    ASSERT_EQ(x.gyro_dps[0], y.gyro_dps[0]);
    differs |= x.acc_g[2] != z.acc_g[2];
    sum += x.acc_g[2];
    sum2 += x.acc_g[2] * x.acc_g[2];
    gsum += x.gyro_dps[0];
    gsum2 += x.gyro_dps[0] * x.gyro_dps[0];
  }
  EXPECT_TRUE(differs);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 190e-6 * std::sqrt(1000.0), 0.1 * 190e-6 * std::sqrt(1000.0));
  EXPECT_LE(std::abs(mean - 1.0), 0.021);  // bias within +-20 mg
  const double gmean = gsum / n, gsd = std::sqrt(gsum2 / n - gmean * gmean);
  EXPECT_NEAR(gsd, 0.014 * std::sqrt(1000.0), 0.1 * 0.014 * std::sqrt(1000.0));
  EXPECT_LE(std::abs(gmean), 1.01);
}

}  // namespace
}  // namespace crazysim::rt
