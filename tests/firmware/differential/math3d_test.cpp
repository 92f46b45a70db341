// The SDK's math3d.h (what an app includes) against the vendored release's math3d.h: every
// function of the SDK's header, wrapped by tests/firmware/differential/math3d_probe.c,
// which is compiled once against each header with the same flags, called on the same
// random inputs (fixed seed; general values in [-3, 3] and small ones in [-1, 1]). An app
// must get the real function's floats: bit-exact (NaN equal to NaN), every function.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <string>

namespace {

struct M3dFunction {
  const char* name;
  void (*fn)(const float* i, float* o);
  int inputs, outputs;
};

}  // namespace

extern "C" const M3dFunction sdk_functions[];
extern "C" const int sdk_function_count;
#ifdef CRAZYSIM_REAL_MATH3D
extern "C" const M3dFunction real_functions[];
extern "C" const int real_function_count;
#endif

namespace {

bool same(float a, float b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0 || (a == 0 && b == 0);
}

TEST(RealMath3d, TheSdksFunctionsGiveTheRealFloats) {
#ifndef CRAZYSIM_REAL_MATH3D
  GTEST_SKIP() << "SKIP: no vendored crazyflie-firmware release at configure time "
                  "(../shared/vendor/crazyflie-firmware); math3d.h is not compared";
#else
  ASSERT_EQ(sdk_function_count, real_function_count);
  std::mt19937 rng(3);
  int differing = 0;
  std::string report;
  for (int f = 0; f < sdk_function_count; ++f) {
    const M3dFunction& s = sdk_functions[f];
    const M3dFunction& r = real_functions[f];
    ASSERT_STREQ(s.name, r.name);
    int differ = 0, cases = 0;
    double max_diff = 0;
    for (int n = 0; n < 4000; ++n) {
      float in[32], out_s[16], out_r[16];
      const float range = n % 2 ? 3.0f : 1.0f;
      for (float& x : in) x = std::uniform_real_distribution<float>(-range, range)(rng);
      for (int k = 0; k < 16; ++k) out_s[k] = out_r[k] = 0;
      s.fn(in, out_s);
      r.fn(in, out_r);
      bool all = true;
      for (int k = 0; k < s.outputs; ++k) {
        if (!same(out_s[k], out_r[k])) {
          all = false;
          const double d = std::fabs(double(out_s[k]) - double(out_r[k]));
          if (!(d <= max_diff)) max_diff = d;
        }
      }
      differ += !all;
      ++cases;
    }
    if (differ > 0) {
      ++differing;
      report += std::string("  ") + s.name + ": " + std::to_string(differ) + " of " +
                std::to_string(cases) + " differ, by up to " + std::to_string(max_diff) + "\n";
    }
  }
  std::cout << sdk_function_count << " functions, " << differing << " differ\n" << report;
  EXPECT_EQ(differing, 0) << report;
#endif
}

}  // namespace
