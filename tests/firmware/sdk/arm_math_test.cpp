// The SDK's arm_sin_f32/arm_cos_f32 are CMSIS-DSP's fast table functions, not libm's: an
// app (and the firmware module, fw_dsp.c) gets the Crazyflie's numbers. The expected values
// were computed by compiling CMSIS_5's arm_sin_f32.c and arm_cos_f32.c (ARM-software/
// CMSIS_5, CMSIS/DSP/Source/FastMathFunctions; the release's vendor/CMSIS is a CMSIS_5
// checkout) in a throwaway harness with sinTable_f32 as arm_common_tables.c prints it
// (sin(2 pi n / 512) to 8 decimals; checked against that file's literals).
#include <gtest/gtest.h>

#include <cmath>

extern "C" float arm_sin_f32(float x);
extern "C" float arm_cos_f32(float x);

namespace {

TEST(SdkArmMath, SinAndCosAreCmsisTableFunctions) {
  struct Case {
    float x, sin, cos;
  };
  const Case cases[] = {
      {0.0f, 0.0f, 1.0f},
      {0.300000012f, 0.295514703f, 0.955318689f},
      {-0.300000012f, -0.295514703f, 0.955318689f},
      {1.0f, 0.841455162f, 0.540292084f},
      {2.5f, 0.598463058f, -0.801131368f},
      {-2.5f, -0.598463058f, -0.801131368f},
      {3.14159274f, 0.0f, -1.0f},
      {-3.14159274f, 0.0f, -1.0f},
      {6.28318548f, 0.0f, 1.0f},
      {10.0f, -0.544016421f, -0.839064658f},
      {-7.76999998f, -0.996465683f, 0.0838822126f},
      {0.0122999996f, 0.0122996876f, 0.999924183f},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(arm_sin_f32(c.x), c.sin) << c.x;
    EXPECT_EQ(arm_cos_f32(c.x), c.cos) << c.x;
  }
}

// Between the table's points the result is a chord, within about 2e-5 of the sine.
TEST(SdkArmMath, TheChordsError) {
  double worst = 0;
  for (float x = -10.0f; x < 10.0f; x += 0.000731f) {
    worst = std::fmax(worst, std::fabs(arm_sin_f32(x) - std::sin(static_cast<double>(x))));
    worst = std::fmax(worst, std::fabs(arm_cos_f32(x) - std::cos(static_cast<double>(x))));
  }
  EXPECT_LT(worst, 2.5e-5);
  EXPECT_GT(worst, 1e-5);  // not libm's
}

}  // namespace
