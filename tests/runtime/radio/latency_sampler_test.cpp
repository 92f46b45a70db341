#include "runtime/radio/latency_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace crazysim::rt {
namespace {

dsl::LatencyModel model(dsl::LatencyModel::Kind kind, double a_s, double b_s) {
  dsl::LatencyModel m;
  m.kind = kind;
  m.a_s = a_s;
  m.b_s = b_s;
  return m;
}

struct Moments {
  double mean = 0, sd = 0, min = 1e300, max = -1e300;
};

Moments sample(const LatencySampler& s, int n) {
  LinkRandom r(42, 0, 1);
  double sum = 0, sum2 = 0;
  Moments m;
  for (int i = 0; i < n; ++i) {
    const double x = static_cast<double>(s.draw(r));
    sum += x;
    sum2 += x * x;
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
  }
  m.mean = sum / n;
  m.sd = std::sqrt(sum2 / n - m.mean * m.mean);
  return m;
}

TEST(LatencySampler, ConstantIsExactInMicroseconds) {
  LatencySampler s(model(dsl::LatencyModel::Kind::Constant, 2e-3, 0));
  LinkRandom r(1, 0, 1);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.draw(r), 2000);
  EXPECT_FALSE(s.always_zero());
  EXPECT_TRUE(LatencySampler(dsl::LatencyModel{}).always_zero());
}

TEST(LatencySampler, UniformHasItsMomentsAndBounds) {
  const auto m =
      sample(LatencySampler(model(dsl::LatencyModel::Kind::Uniform, 2e-3, 10e-3)), 200000);
  EXPECT_NEAR(m.mean, 6000, 20);
  EXPECT_NEAR(m.sd, 8000 / std::sqrt(12.0), 20);
  EXPECT_GE(m.min, 2000);
  EXPECT_LE(m.max, 10000);
}

TEST(LatencySampler, NormalHasItsMoments) {
  const auto m = sample(LatencySampler(model(dsl::LatencyModel::Kind::Normal, 8e-3, 2e-3)), 200000);
  EXPECT_NEAR(m.mean, 8000, 20);
  EXPECT_NEAR(m.sd, 2000, 20);
}

TEST(LatencySampler, NormalIsClampedAtZero) {
  // mean 0: half the draws are clamped, so the mean is sd / sqrt(2 pi), never below 0.
  const auto m = sample(LatencySampler(model(dsl::LatencyModel::Kind::Normal, 0, 4e-3)), 200000);
  EXPECT_GE(m.min, 0);
  EXPECT_NEAR(m.mean, 4000 / std::sqrt(2 * M_PI), 20);
}

// A recorded histogram: 1 ms bins at 2, 3, 4 and 6 ms with weights 1, 4, 2, 1. Draws fall
// in each bin by its weight, uniformly inside it: the mean is the weighted mean of the
// bins' centres, the variance that of the centres plus bin^2 / 12.
TEST(LatencySampler, RecordedHistogramDrawsInsideEachBinByWeight) {
  dsl::LatencyModel h;
  h.kind = dsl::LatencyModel::Kind::Histogram;
  h.histogram = {{2e-3, 1}, {3e-3, 4}, {4e-3, 2}, {6e-3, 1}};
  h.histogram_bin_s = 1e-3;
  LatencySampler s(h);
  LinkRandom r(5, 0, 1);
  const int n = 200000;
  std::map<int, int> per_bin;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = double(s.draw(r));
    ++per_bin[int(x / 1000)];
    sum += x;
    sum2 += x * x;
  }
  // Only bins 2, 3, 4 and 6, but for draws rounded up to a bin's upper edge (a whole us).
  EXPECT_EQ(per_bin.begin()->first, 2);
  EXPECT_EQ(per_bin.rbegin()->first, 7);
  EXPECT_LT(per_bin[5] + per_bin[7], 80);  // 0.5 us of 1000: about 38 of 200000
  EXPECT_NEAR(per_bin[2] / double(n), 1 / 8.0, 0.005);
  EXPECT_NEAR(per_bin[3] / double(n), 4 / 8.0, 0.005);
  EXPECT_NEAR(per_bin[6] / double(n), 1 / 8.0, 0.005);
  const double mean = (2.5 * 1 + 3.5 * 4 + 4.5 * 2 + 6.5 * 1) / 8 * 1000;  // 4000 us
  const double var_centres = (1 * std::pow(2500 - mean, 2) + 4 * std::pow(3500 - mean, 2) +
                              2 * std::pow(4500 - mean, 2) + 1 * std::pow(6500 - mean, 2)) /
                             8;
  const double m = sum / n, sd = std::sqrt(sum2 / n - m * m);
  EXPECT_NEAR(m, mean, 10);
  EXPECT_NEAR(sd, std::sqrt(var_centres + 1e6 / 12), 10);
}

TEST(LatencySampler, HistogramPicksEachValueByWeight) {
  dsl::LatencyModel h;
  h.kind = dsl::LatencyModel::Kind::Histogram;
  h.histogram = {{1e-3, 1}, {5e-3, 2}, {20e-3, 1}, {30e-3, 0}};
  h.histogram_bin_s = 0;  // exact values
  LatencySampler s(h);
  LinkRandom r(3, 0, 1);
  std::map<dsl::SimTime, int> count;
  const int n = 100000;
  for (int i = 0; i < n; ++i) ++count[s.draw(r)];
  EXPECT_EQ(count.size(), 3u);  // zero weight is never drawn
  EXPECT_NEAR(count[1000] / double(n), 0.25, 0.01);
  EXPECT_NEAR(count[5000] / double(n), 0.50, 0.01);
  EXPECT_NEAR(count[20000] / double(n), 0.25, 0.01);
}

TEST(LatencySampler, EmptyHistogramIsZero) {
  dsl::LatencyModel h;
  h.kind = dsl::LatencyModel::Kind::Histogram;
  LatencySampler s(h);
  LinkRandom r(3, 0, 1);
  EXPECT_EQ(s.draw(r), 0);
  EXPECT_TRUE(s.always_zero());
}

TEST(LinkRandom, StreamsDependOnSeedDroneAndStream) {
  LinkRandom a(1, 0, 7), b(1, 0, 7), c(2, 0, 7), d(1, 1, 7), e(1, 0, 8);
  const auto x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  EXPECT_NE(x, d.next());
  EXPECT_NE(x, e.next());
}

}  // namespace
}  // namespace crazysim::rt
