#include "runtime/report/seed_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "runtime/report/suite_outcome.h"

namespace crazysim::rt::report {
namespace {

// One run of a seed sweep with one statistical expectation of the given margin.
RunResult seed_run(const std::string& variant, std::uint64_t seed, double margin,
                   double share = 0.95, bool must_fail = false) {
  RunResult r;
  r.file = "g.scn";
  r.variant = variant;
  r.seed = seed;
  r.verdict = Verdict::Pass;  // a statistical expectation never fails its run
  ExpectationResult e;
  e.name = "drift";
  e.line = 7;
  e.text = "max speed(cf1) <= 0.2 m/s";
  e.unit = "m/s";
  e.margin = margin;
  e.seed_share = share;
  e.must_fail = must_fail;
  bool held = margin >= 0;
  e.verdict =
      must_fail ? (held ? Verdict::Fail : Verdict::XFail) : (held ? Verdict::Pass : Verdict::Fail);
  ExpectationResult plain;
  plain.name = "line8";
  plain.line = 8;
  plain.verdict = Verdict::Pass;
  r.expectations = {e, plain};
  return r;
}

std::vector<RunResult> sweep(const std::string& prefix, const std::vector<double>& margins,
                             double share) {
  std::vector<RunResult> runs;
  for (std::size_t i = 0; i < margins.size(); ++i) {
    std::uint64_t seed = i + 1;
    runs.push_back(seed_run(prefix + "seed=" + std::to_string(seed), seed, margins[i], share));
  }
  return runs;
}

TEST(SeedGroup, DropsTheSeedFromTheVariant) {
  EXPECT_EQ(seed_group("seed=3"), "");
  EXPECT_EQ(seed_group("seed=3,ctrl=pid"), "ctrl=pid");
  EXPECT_EQ(seed_group("latency=20ms,seed=12"), "latency=20ms");
  EXPECT_EQ(seed_group("a=1,seed=3,b=x"), "a=1,b=x");
  EXPECT_EQ(seed_group("latency=20ms"), "latency=20ms");
  EXPECT_EQ(seed_group("myseed=3,seed_x=4"), "myseed=3,seed_x=4");
  EXPECT_EQ(seed_group(""), "");
}

TEST(SeedStatistics, HoldsWhenEnoughSeedsSatisfyIt) {
  // 7 of 10 seeds hold: enough for 50 %, not for 95 % (which needs all 10 of 10).
  std::vector<double> m = {0.08, -0.02, -0.1, -0.01, 0.04, 0.03, 0.003, 0.05, 0.06, 0.002};
  auto loose = seed_statistics(sweep("", m, 0.5));
  ASSERT_EQ(loose.size(), 1u);
  EXPECT_EQ(loose[0].seeds, 10);
  EXPECT_EQ(loose[0].satisfied, 7);
  EXPECT_EQ(loose[0].required, 5);
  EXPECT_EQ(loose[0].verdict, Verdict::Pass);
  auto tight = seed_statistics(sweep("", m, 0.95));
  EXPECT_EQ(tight[0].required, 10);
  EXPECT_EQ(tight[0].verdict, Verdict::Fail);
  EXPECT_DOUBLE_EQ(*tight[0].worst_margin, -0.1);
  EXPECT_EQ(*tight[0].worst_seed, 3u);
  EXPECT_DOUBLE_EQ(*tight[0].median_margin, 0.0165);  // (0.003 + 0.03) / 2
  ASSERT_EQ(tight[0].outcomes.size(), 10u);
  EXPECT_EQ(tight[0].outcomes[2].verdict, Verdict::Fail);
  EXPECT_EQ(tight[0].outcomes[9].seed, 10u);
  EXPECT_EQ(tight[0].group, "");
  EXPECT_EQ(statistic_summary(tight[0]),
            "7 of 10 seeds satisfy it (10 needed, in 95 % of seeds); worst margin -0.1 m/s "
            "(seed 3), median margin 0.0165 m/s");
}

TEST(SeedStatistics, ExactShareIsEnough) {
  // 19 of 20 is exactly 95 %.
  std::vector<double> m(20, 0.1);
  m[4] = -0.1;
  auto s = seed_statistics(sweep("", m, 0.95));
  EXPECT_EQ(s[0].required, 19);
  EXPECT_EQ(s[0].verdict, Verdict::Pass);
}

TEST(SeedStatistics, GroupsByTheOtherSweptParameters) {
  auto a = sweep("latency=0ms,", {0.1, 0.1, 0.1}, 0.95);
  auto b = sweep("latency=20ms,", {0.1, -0.1, 0.1}, 0.95);
  std::vector<RunResult> runs;
  // Interleaved and reversed: the statistics must not depend on the order of the runs.
  for (std::size_t i = 0; i < 3; ++i) {
    runs.push_back(b[2 - i]);
    runs.push_back(a[i]);
  }
  auto s = seed_statistics(runs);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].group, "latency=0ms");
  EXPECT_EQ(s[0].verdict, Verdict::Pass);
  EXPECT_EQ(s[1].group, "latency=20ms");
  EXPECT_EQ(s[1].verdict, Verdict::Fail);
  EXPECT_EQ(s[1].outcomes[0].variant, "latency=20ms,seed=1");
  std::reverse(runs.begin(), runs.end());
  auto again = seed_statistics(runs);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].outcomes[1].variant, s[1].outcomes[1].variant);
  EXPECT_EQ(again[1].satisfied, s[1].satisfied);
}

TEST(SeedStatistics, ARunWithErrorsIsASeedThatDoesNotSatisfyIt) {
  auto runs = sweep("", {0.1, 0.1}, 0.5);
  RunResult broken;
  broken.file = "g.scn";
  broken.variant = "seed=3";
  broken.seed = 3;
  broken.verdict = Verdict::Error;  // died before any expectation was judged
  runs.insert(runs.begin(), broken);
  auto s = seed_statistics(runs);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].seeds, 3);
  EXPECT_EQ(s[0].satisfied, 2);
  EXPECT_EQ(s[0].outcomes[2].verdict, Verdict::Error);
  EXPECT_EQ(s[0].verdict, Verdict::Pass);  // 2 of 3 >= 50 %
}

TEST(SeedStatistics, FailsInAShareOfSeeds) {
  // `expect ... fails in 50 % of seeds`: satisfied by the seeds where it fails.
  std::vector<RunResult> runs;
  runs.push_back(seed_run("seed=1", 1, -0.2, 0.5, true));
  runs.push_back(seed_run("seed=2", 2, 0.1, 0.5, true));
  auto s = seed_statistics(runs);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].must_fail);
  EXPECT_EQ(s[0].satisfied, 1);
  EXPECT_EQ(s[0].verdict, Verdict::XFail);
  EXPECT_DOUBLE_EQ(*s[0].worst_margin, 0.1);  // the seed closest to holding
  EXPECT_EQ(*s[0].worst_seed, 2u);
}

TEST(SeedStatistics, CountInTheSuiteOutcome) {
  std::vector<double> m = {0.1, -0.1};
  auto runs = sweep("", m, 0.95);
  SuiteOutcome o = suite_outcome(runs);
  EXPECT_EQ(o.pass, 2);  // the runs themselves pass
  EXPECT_EQ(o.stat_fail, 1);
  EXPECT_EQ(o.exit_code(), 1);
  EXPECT_EQ(outcome_line(o), "2 runs: 2 pass, 0 fail, 0 error; 1 over seeds: 0 pass, 1 fail");
  auto fine = sweep("", {0.1, 0.1}, 0.95);
  EXPECT_EQ(suite_outcome(fine).exit_code(), 0);
}

TEST(SeedStatistics, NoneWithoutStatisticalExpectations) {
  auto runs = sweep("", {0.1}, 0.5);
  runs[0].expectations[0].seed_share.reset();
  EXPECT_TRUE(seed_statistics(runs).empty());
  EXPECT_EQ(outcome_line(suite_outcome(runs)), "1 run: 1 pass, 0 fail, 0 error");
}

}  // namespace
}  // namespace crazysim::rt::report
