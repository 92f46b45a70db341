#include "firmware/sensor_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::fw {
namespace {

// A still drone with a gyro bias and an accelerometer reading 1.02 g: after 1024 samples
// the gyro reads zero, after 200 the accelerometer reads 1 g.
TEST(SensorCalibration, StillDroneGetsBiasAndScale) {
  SensorCalibration c;
  const Axis3f bias{0.7f, -0.4f, 0.9f};
  for (int i = 0; i < SensorCalibration::kBiasSamples; ++i) {
    Axis3f acc{0.01f, -0.01f, 1.02f};
    // Noise of +-0.4 deg/s, as the simulated BMI088.
    const float n = (i % 2 == 0) ? 0.4f : -0.4f;
    Axis3f gyro{bias.x + n, bias.y - n, bias.z + n};
    c.apply(&acc, &gyro);
    if (i == SensorCalibration::kAccScaleSamples - 2) {
      EXPECT_FALSE(c.acc_scale_found());
    }
    if (i < SensorCalibration::kBiasSamples - 1) {
      EXPECT_FALSE(c.gyro_bias_found());
      EXPECT_FLOAT_EQ(gyro.x, bias.x + n);  // uncorrected until found
    }
  }
  ASSERT_TRUE(c.gyro_bias_found());
  ASSERT_TRUE(c.acc_scale_found());
  EXPECT_NEAR(c.gyro_bias_dps().x, bias.x, 1e-4);
  EXPECT_NEAR(c.gyro_bias_dps().y, bias.y, 1e-4);
  EXPECT_NEAR(c.gyro_bias_dps().z, bias.z, 1e-4);
  EXPECT_NEAR(c.acc_scale(), std::sqrt(0.0002 + 1.02 * 1.02), 1e-5);
  Axis3f acc{0.0f, 0.0f, 1.02f};
  Axis3f gyro{bias.x + 10.0f, bias.y, bias.z};
  c.apply(&acc, &gyro);
  EXPECT_NEAR(gyro.x, 10.0f, 1e-4);
  EXPECT_NEAR(gyro.y, 0.0f, 1e-4);
  EXPECT_NEAR(acc.z, 1.0f, 1e-4);
}

// A drone that moves during the first block (variance over the threshold) is calibrated
// from the next still block.
TEST(SensorCalibration, MovingBlockIsRejected) {
  SensorCalibration c;
  for (int i = 0; i < SensorCalibration::kBiasSamples; ++i) {
    Axis3f acc{0, 0, 1};
    Axis3f gyro{(i % 2 == 0) ? 30.0f : -30.0f, 0, 0};
    c.apply(&acc, &gyro);
  }
  EXPECT_FALSE(c.gyro_bias_found());
  for (int i = 0; i < SensorCalibration::kBiasSamples; ++i) {
    Axis3f acc{0, 0, 1};
    Axis3f gyro{1.5f, 0, 0};
    c.apply(&acc, &gyro);
  }
  EXPECT_TRUE(c.gyro_bias_found());
  EXPECT_NEAR(c.gyro_bias_dps().x, 1.5f, 1e-5);
}

}  // namespace
}  // namespace crazysim::fw
