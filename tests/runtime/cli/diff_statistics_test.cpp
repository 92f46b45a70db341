// The difference statistics of `crazysim firmware diff` on made-up series: max and when,
// rms, the first sample above the tolerance and both values then, angles wrapped, state
// words compared bit by bit, NaN on one side.
#include "runtime/cli/diff_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace crazysim::cli {
namespace {

TEST(DiffStatistics, MaxRmsAndFirstExceedance) {
  const std::vector<double> t{0.000, 0.001, 0.002, 0.003, 0.004};
  const std::vector<double> a{1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> b{1.0, 2.5, 2.0, 4.0, 7.0};  // differences 0, 0.5, 1, 0, 2
  const DiffStatistics s = diff_series(t, a, b, 0.75);
  EXPECT_EQ(s.samples, 5);
  EXPECT_DOUBLE_EQ(s.max, 2.0);
  EXPECT_DOUBLE_EQ(s.max_at_s, 0.004);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt((0.25 + 1.0 + 4.0) / 5.0));
  ASSERT_TRUE(s.first_above_s.has_value());
  EXPECT_DOUBLE_EQ(*s.first_above_s, 0.002);  // 1 > 0.75; 0.5 is not
  EXPECT_DOUBLE_EQ(s.a_at_first, 3.0);
  EXPECT_DOUBLE_EQ(s.b_at_first, 2.0);
  EXPECT_EQ(s.above, 2);
}

TEST(DiffStatistics, EqualToTheToleranceIsWithin) {
  const std::vector<double> t{0, 1, 2};
  const DiffStatistics s = diff_series(t, {0, 0, 0}, {0.5, -0.5, 0.25}, 0.5);
  EXPECT_FALSE(s.first_above_s.has_value());
  EXPECT_EQ(s.above, 0);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
  EXPECT_DOUBLE_EQ(s.max_at_s, 0);  // the first time of the largest
  DiffAccumulator acc(DiffKind::Plain, 0.5);
  for (std::size_t k = 0; k < t.size(); ++k) acc.add(t[k], 0, 0.5);
  EXPECT_TRUE(acc.within());
}

TEST(DiffStatistics, IdenticalSeriesAreZero) {
  const DiffStatistics s = diff_series({0, 1}, {3, 4}, {3, 4}, 0);
  EXPECT_EQ(s.max, 0);
  EXPECT_EQ(s.rms, 0);
  EXPECT_FALSE(s.first_above_s.has_value());
  const DiffStatistics none = diff_series({}, {}, {}, 0);
  EXPECT_EQ(none.samples, 0);
  EXPECT_EQ(none.rms, 0);
}

TEST(DiffStatistics, AnglesWrapAround) {
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::Angle, 179, -179), 2);
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::Angle, -170, 170), 20);
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::Angle, 10, 20), 10);
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::Angle, 0, 720), 0);
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::Plain, 179, -179), 358);
  const DiffStatistics s = diff_series({0, 1}, {179, 180}, {-179, -180}, 1, DiffKind::Angle);
  EXPECT_DOUBLE_EQ(s.max, 2);
  EXPECT_DOUBLE_EQ(*s.first_above_s, 0);
}

TEST(DiffStatistics, StateWordsCountDifferingBits) {
  // supervisor.info: 4 (auto-armed) against 516 (auto-armed, HL finished): one bit.
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::BitField, 4, 516), 1);
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::BitField, 0, 0xFF), 8);
  EXPECT_DOUBLE_EQ(sample_difference(DiffKind::BitField, 30, 30), 0);
  const DiffStatistics s =
      diff_series({0, 0.04, 0.08}, {4, 4, 30}, {4, 516, 542}, 0, DiffKind::BitField);
  EXPECT_DOUBLE_EQ(s.max, 1);
  EXPECT_DOUBLE_EQ(*s.first_above_s, 0.04);
  EXPECT_EQ(s.above, 2);
}

TEST(DiffStatistics, OneSidedNanIsAboveAnyTolerance) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const DiffStatistics s = diff_series({0, 1, 2}, {1, nan, nan}, {1, 2, nan}, 1e9);
  EXPECT_TRUE(std::isinf(s.max));
  EXPECT_DOUBLE_EQ(s.max_at_s, 1);
  EXPECT_EQ(s.nan_samples, 1);  // both NaN at t = 2 are equal
  EXPECT_EQ(s.above, 1);
  EXPECT_TRUE(std::isinf(s.rms));
}

}  // namespace
}  // namespace crazysim::cli
