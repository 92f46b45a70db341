#include "runtime/report/terminal_text.h"

#include <gtest/gtest.h>

#include "tests/runtime/report/sample_run.h"

namespace crazysim::rt::report {
namespace {

using testing::sample_run;

// A refused run says so and prints no margin: its expectations were not judged.
TEST(TerminalText, ARefusedRunPrintsNoMargin) {
  RunResult r = testing::sample_run();
  r.verdict = Verdict::Error;
  r.sim_time_s = 0;
  for (auto& e : r.expectations) withdraw_verdict(e, "not judged: the run had errors");
  TerminalStyle style;
  EXPECT_NE(run_line(r, style).find("ERROR (the scenario has errors)"), std::string::npos)
      << run_line(r, style);
  const std::string lines = detail_lines(r, style);
  EXPECT_EQ(lines.find("margin"), std::string::npos) << lines;
  EXPECT_EQ(lines.find("pass"), std::string::npos) << lines;
  EXPECT_NE(lines.find("not judged: the run had errors"), std::string::npos) << lines;
}

TEST(TerminalText, RunLineHasVerdictAndTime) {
  rt::RunResult r = sample_run("s/a.scn", "latency=20ms");
  EXPECT_EQ(run_line(r, {}),
            "s/a.scn [latency=20ms]: FAIL (3 expectations, 10.0 s simulated in 1.23 s, 8.1x real "
            "time)\n");
  r.verdict = rt::Verdict::Pass;
  EXPECT_NE(run_line(r, {}).find(": PASS ("), std::string::npos);
}

TEST(TerminalText, ExpectationsUnderAFailedRunOnly) {
  rt::RunResult r = sample_run("s/a.scn");
  std::string d = detail_lines(r, {});
  EXPECT_NE(d.find("  s/a.scn:12: fail  apart: separation(cf) >= 0.3 m  margin -0.042 m at 4.200 s "
                   "(cf1, cf2)\n"),
            std::string::npos)
      << d;
  EXPECT_NE(d.find("  s/a.scn:13: pass  low: altitude(cf) <= 2 m  margin +0.900 m"),
            std::string::npos)
      << d;
  EXPECT_NE(d.find("s/a.scn:14: xfail crashes: not crashed(cf) fails at 6.500 s (cf1)"),
            std::string::npos)
      << d;
  EXPECT_NE(d.find("event at 6.500 s: cf1 crash: hit the ground"), std::string::npos) << d;
  r.verdict = rt::Verdict::Pass;
  EXPECT_EQ(detail_lines(r, {}), "");
  TerminalStyle verbose;
  verbose.verbose = true;
  EXPECT_NE(detail_lines(r, verbose).find("s/a.scn:12:"), std::string::npos);
}

TEST(TerminalText, ColourOnlyWhenAsked) {
  rt::RunResult r = sample_run();
  EXPECT_EQ(run_line(r, {}).find('\033'), std::string::npos);
  EXPECT_EQ(detail_lines(r, {}).find('\033'), std::string::npos);
  TerminalStyle color;
  color.color = true;
  EXPECT_NE(run_line(r, color).find("\033[31m\033[1mFAIL\033[0m"), std::string::npos);
  SuiteOutcome four;
  four.pass = 3;
  four.fail = 1;
  EXPECT_EQ(summary_line(four, {30, 2, 3.5}, {}),
            "4 runs: 3 pass, 1 fail, 0 error; 30.0 s simulated in 2.00 s (3.50 s of runs) -> "
            "FAIL\n");
}

TEST(TerminalText, ARunThatNeverFlewSaysItHasErrors) {
  // It printed "ERROR (0 expectations, 0.0 s simulated in 0.00 s, 0.0x real time)".
  rt::RunResult r;
  r.file = "s/broken.scn";
  r.verdict = rt::Verdict::Error;
  EXPECT_EQ(run_line(r, {}), "s/broken.scn: ERROR (the scenario has errors)\n");
}

TEST(TerminalText, AnErrorOutsideTheRunsIsNoPass) {
  // `crazysim check empty_folder/` printed "0 runs: ... -> PASS" and exited 2.
  SuiteOutcome o;
  o.other_error = true;
  EXPECT_EQ(summary_line(o, {}, {}),
            "0 runs: 0 pass, 0 fail, 0 error; errors above; 0.0 s simulated in 0.00 s (0.00 s of "
            "runs) -> ERROR\n");
  EXPECT_EQ(o.exit_code(), 2);
}

// A suite a signal stopped: how many runs it did not fly, and never PASS.
TEST(TerminalText, AnInterruptedSuiteIsIncomplete) {
  SuiteOutcome o;
  o.pass = 2;
  o.interrupted_by = "SIGINT";
  o.not_flown = 5;
  EXPECT_EQ(summary_line(o, {20, 1.5, 2.9}, {}),
            "2 runs: 2 pass, 0 fail, 0 error; 5 not flown (stopped by SIGINT); 20.0 s simulated "
            "in 1.50 s (2.90 s of runs) -> INCOMPLETE\n");
}

TEST(TerminalText, ARunThatJudgedNothingIsEmptyNotPass) {
  rt::RunResult r = sample_run("s/none.scn");
  r.verdict = rt::Verdict::Empty;
  r.expectations.clear();
  r.events.clear();
  EXPECT_EQ(run_line(r, {}),
            "s/none.scn: EMPTY (no expectations, 10.0 s simulated in 1.23 s, 8.1x real time)\n");
  r = sample_run("s/vacuous.scn");
  r.verdict = rt::Verdict::Empty;
  r.events.clear();
  for (auto& e : r.expectations) {
    e.verdict = rt::Verdict::Pass;
    e.vacuous = true;
  }
  EXPECT_NE(run_line(r, {}).find(": EMPTY (3 expectations, none judged, "), std::string::npos);
  // Its expectations are shown, as under a failed run, each saying why.
  const std::string d = detail_lines(r, {});
  EXPECT_NE(d.find("s/vacuous.scn:13: pass  low: altitude(cf) <= 2 m  margin +0.900 m at 5.000 s "
                   "(cf2)  nothing was judged (vacuous)\n"),
            std::string::npos)
      << d;
  TerminalStyle color;
  color.color = true;
  EXPECT_NE(run_line(r, color).find("\033[36m\033[1mEMPTY\033[0m"), std::string::npos);
}

TEST(TerminalText, TheSummaryOfASuiteWithEmptyRuns) {
  SuiteOutcome o;
  o.pass = 2;
  o.empty = 2;
  o.empty_runs = {"s/a.scn", "s/b.scn [x=1]"};
  EXPECT_EQ(empty_runs_line(o, {}),
            "2 runs judged nothing (no expectation, or none judged; exit 5 unless --allow-empty): "
            "s/a.scn, s/b.scn [x=1]\n");
  EXPECT_EQ(summary_line(o, {4, 1, 1}, {}),
            "4 runs: 2 pass, 0 fail, 0 error, 2 empty; 4.0 s simulated in 1.00 s (1.00 s of runs) "
            "-> EMPTY\n");
  o.allow_empty = true;
  EXPECT_NE(empty_runs_line(o, {}).find("; allowed by --allow-empty): "), std::string::npos);
  EXPECT_NE(summary_line(o, {4, 1, 1}, {}).find("-> PASS\n"), std::string::npos);
  o.allow_empty = false;
  o.fail = 1;
  EXPECT_NE(empty_runs_line(o, {}).find("the errors or failures decide the exit code"),
            std::string::npos);
  EXPECT_NE(summary_line(o, {4, 1, 1}, {}).find("-> FAIL\n"), std::string::npos);
  EXPECT_EQ(empty_runs_line(SuiteOutcome{}, {}), "");
}

TEST(TerminalText, StatisticsOverSeeds) {
  auto runs = rt::report::testing::seed_sweep_runs("s/g.scn");
  auto stats = rt::report::seed_statistics(runs);
  EXPECT_EQ(
      statistics_lines(stats, {}),
      "s/g.scn:13: FAIL over seeds  low: altitude(cf) <= 2 m in 95 % of seeds\n"
      "  2 of 3 seeds satisfy it (3 needed, in 95 % of seeds); worst margin -0.05 m (seed 2), "
      "median margin 0.1 m\n"
      "  unsatisfied seeds: 2 (margin -0.05 m)\n");
  TerminalStyle verbose;
  verbose.verbose = true;
  EXPECT_NE(statistics_lines(stats, verbose)
                .find("  seeds: 1 (pass, margin 0.1 m), 2 (fail, margin -0.05 m), 3 (pass, "
                      "margin 0.3 m)\n"),
            std::string::npos);
  // Under a run, the seed's own outcome is marked as judged over the seeds.
  EXPECT_NE(detail_lines(runs[1], verbose).find("[this seed; judged in 95 % of seeds]"),
            std::string::npos);
  rt::report::SuiteOutcome o = rt::report::suite_outcome(runs);
  EXPECT_EQ(summary_line(o, {30, 1, 1}, {}),
            "3 runs: 3 pass, 0 fail, 0 error; 1 over seeds: 0 pass, 1 fail; 30.0 s simulated in "
            "1.00 s (1.00 s of runs) -> FAIL\n");
}

}  // namespace
}  // namespace crazysim::rt::report
