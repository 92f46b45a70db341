// Sweeps: ranges with a step and units, lists from a `let`, and one error per cause.
#include <gtest/gtest.h>

#include "dsl/frontend.h"
#include "tests/dsl/scenario_fixture.h"

namespace crazysim::dsl {
namespace {

using testing::diagnostics_text;
using testing::kHeader;

TEST(Sweeps, RangeWithUnitsAndAStep) {
  LoadResult r = load_scenario_text(
      std::string(kHeader) + "sweep lat in 50 ms .. 100 ms step 10 ms\nradio { latency lat }\n",
      "t.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  ASSERT_EQ(r.variants.size(), 6u);
  EXPECT_EQ(r.variants[0].variant, "lat=50ms");
  EXPECT_EQ(r.variants[1].variant, "lat=60ms");
  EXPECT_EQ(r.variants[5].variant, "lat=100ms");
  EXPECT_NEAR(r.variants[3].radios[0].uplink.a_s, 0.08, 1e-12);
}

TEST(Sweeps, RangeOfDecimals) {
  LoadResult r = load_scenario_text(std::string(kHeader) +
                                        "sweep gain in 0.5 .. 1.5 step 0.25\n"
                                        "at 1 s: cf1.takeoff(height: gain * 1 m)\n",
                                    "t.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  ASSERT_EQ(r.variants.size(), 5u);
  EXPECT_EQ(r.variants[1].variant, "gain=0.75");
  EXPECT_DOUBLE_EQ(std::get<Takeoff>(r.variants[4].timeline[0].body).height_m, 1.5);
}

TEST(Sweeps, AStepThatDoesNotDivideTheSpanStopsBeforeTheEnd) {
  LoadResult r = load_scenario_text(std::string(kHeader) + "sweep x in 1 .. 2 step 0.4\n", "t.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  ASSERT_EQ(r.variants.size(), 3u);  // 1, 1.4, 1.8
  EXPECT_EQ(r.variants[2].variant, "x=1.8");
}

TEST(Sweeps, OverALetList) {
  LoadResult r = load_scenario_text(std::string(kHeader) +
                                        "let latencies = [5 ms, 20 ms]\n"
                                        "sweep lat in latencies\nradio { latency lat }\n",
                                    "t.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  ASSERT_EQ(r.variants.size(), 2u);
  EXPECT_EQ(r.variants[1].variant, "lat=20ms");
  EXPECT_DOUBLE_EQ(r.variants[1].radios[0].uplink.a_s, 0.02);
}

TEST(Sweeps, ABrokenLetIsReportedOnceByTheVariant) {
  LoadResult r = load_scenario_text(std::string(kHeader) +
                                        "let xs = [1 m + 1 s]\n"
                                        "sweep x in xs\n",
                                    "t.scn");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 2u) << diagnostics_text(r);
  EXPECT_EQ(r.diagnostics[0].message,
            "the values of `sweep x` must be known before the variants run");
  EXPECT_EQ(r.diagnostics[1].message, "cannot add seconds to metres");
}

TEST(Sweeps, LoopsTakeAStepToo) {
  LoadResult r = load_scenario_text(std::string(kHeader) +
                                        "for t in 1 s .. 2 s step 500 ms {\n"
                                        "  at t: cf1.go_to(position: (0, 0, 1) m)\n}\n",
                                    "t.scn");
  ASSERT_TRUE(r.ok()) << diagnostics_text(r);
  ASSERT_EQ(r.variants[0].timeline.size(), 3u);
  EXPECT_EQ(r.variants[0].timeline[1].time, 1500000);
}

TEST(Sweeps, NoStepWhereItMeansNothing) {
  LoadResult r =
      load_scenario_text(std::string(kHeader) +
                             "fleet f = line(count: 4, spacing: 1 m, origin: (0, 2, 0) m)\n"
                             "at 1 s: f[1..3 step 2].takeoff(height: 1 m)\n",
                         "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u) << diagnostics_text(r);
  EXPECT_EQ(r.diagnostics[0].message, "a slice takes no `step`");
  r = load_scenario_text(
      std::string(kHeader) + "expect altitude(cf1) <= 2 m during 1 s .. 2 s step 1 s\n", "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u) << diagnostics_text(r);
  EXPECT_EQ(r.diagnostics[0].message, "a window takes no `step`");
  r = load_scenario_text(std::string(kHeader) + "sweep x in 1 .. 2 step 0\n", "t.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u) << diagnostics_text(r);
  EXPECT_EQ(r.diagnostics[0].message, "the step of a range must be positive, got 0");
}

}  // namespace
}  // namespace crazysim::dsl
