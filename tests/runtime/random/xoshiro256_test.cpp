#include "runtime/random/xoshiro256.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace crazysim::rt {
namespace {

// The reference implementation's outputs for the state {1, 2, 3, 4}.
TEST(Xoshiro256ss, MatchesTheReferenceSequence) {
  Xoshiro256ss g({1, 2, 3, 4});
  EXPECT_EQ(g.next(), 11520u);
  EXPECT_EQ(g.next(), 0u);
  EXPECT_EQ(g.next(), 1509978240u);
  EXPECT_EQ(g.next(), 1215971899390074240u);
}

// splitmix64 from 0: the published first two outputs.
TEST(Splitmix64, MatchesTheReferenceSequence) {
  std::uint64_t x = 0;
  EXPECT_EQ(splitmix64_next(x), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(splitmix64_next(x), 0x6E789E6AA1B965F4ull);
}

TEST(Xoshiro256ss, UniformStaysInTheUnitInterval) {
  Xoshiro256ss g({5, 6, 7, 8});
  double lo = 1, hi = 0, sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = g.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 10000, 0.5, 0.01);  // 3.5 sigma of the mean (deterministic: the seed is fixed)
}

}  // namespace
}  // namespace crazysim::rt
