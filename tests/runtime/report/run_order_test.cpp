#include "runtime/report/run_order.h"

#include <gtest/gtest.h>

namespace crazysim::rt::report {
namespace {

TEST(NaturalCompare, NumbersCompareByValue) {
  EXPECT_LT(natural_compare("latency=20ms", "latency=100ms"), 0);
  EXPECT_GT(natural_compare("latency=100ms", "latency=20ms"), 0);
  EXPECT_LT(natural_compare("seed=2", "seed=10"), 0);
  EXPECT_LT(natural_compare("wind=0.25", "wind=0.5"), 0);
  EXPECT_EQ(natural_compare("a=1", "a=1"), 0);
  EXPECT_LT(natural_compare("", "a"), 0);
  EXPECT_NE(natural_compare("a=01", "a=1"), 0);  // equal value, still a total order
}

TEST(RunOrder, ByFileThenVariantThenSeed) {
  std::vector<RunResult> runs(5);
  runs[0].file = "b.scn";
  runs[1].file = "a.scn", runs[1].variant = "latency=100ms";
  runs[2].file = "a.scn", runs[2].variant = "latency=20ms";
  runs[3].file = "a.scn", runs[3].variant = "latency=20ms", runs[3].seed = 1;
  runs[4].file = "a.scn";
  auto order = report_order(runs);
  EXPECT_EQ(order, (std::vector<std::size_t>{4, 2, 3, 1, 0}));
  sort_runs(runs);
  EXPECT_EQ(runs[0].variant, "");
  EXPECT_EQ(runs[1].variant, "latency=20ms");
  EXPECT_EQ(runs[4].file, "b.scn");
}

}  // namespace
}  // namespace crazysim::rt::report
