// What a suite adds up to (runtime/report/suite_outcome.h): the counts per verdict and the
// exit code, 2 (errors) > 1 (a failure) > 5 (a run judged nothing) > 0.
#include "runtime/report/suite_outcome.h"

#include <gtest/gtest.h>

#include "tests/runtime/report/sample_run.h"

namespace crazysim::rt::report {
namespace {

RunResult run(const std::string& file, Verdict v) {
  RunResult r;
  r.file = file;
  r.verdict = v;
  return r;
}

TEST(SuiteOutcome, ExitCodesInTheirOrder) {
  const RunResult pass = run("p.scn", Verdict::Pass), fail = run("f.scn", Verdict::Fail),
                  error = run("e.scn", Verdict::Error), empty = run("n.scn", Verdict::Empty);
  EXPECT_EQ(suite_outcome({pass}).exit_code(), 0);
  EXPECT_EQ(suite_outcome({pass, empty}).exit_code(), 5);
  EXPECT_EQ(suite_outcome({empty}).exit_code(), 5);
  EXPECT_EQ(suite_outcome({fail, empty}).exit_code(), 1);
  EXPECT_EQ(suite_outcome({fail, empty, error}).exit_code(), 2);
  EXPECT_EQ(suite_outcome({}).exit_code(), 0);  // nothing asked (an empty shard)
  SuiteOutcome allowed = suite_outcome({pass, empty});
  allowed.allow_empty = true;
  EXPECT_EQ(allowed.exit_code(), 0);
  SuiteOutcome other = suite_outcome({empty});
  other.other_error = true;
  EXPECT_EQ(other.exit_code(), 2);
}

TEST(SuiteOutcome, CountsAndListsTheEmptyRunsInTheOrderGiven) {
  RunResult b = run("b.scn", Verdict::Empty);
  b.variant = "x=1";
  const SuiteOutcome o = suite_outcome(
      {run("c.scn", Verdict::Empty), run("a.scn", Verdict::Pass), b, run("d.scn", Verdict::XFail)});
  EXPECT_EQ(o.pass, 2);  // an all-xfail run counts as pass
  EXPECT_EQ(o.empty, 2);
  EXPECT_EQ(o.empty_runs, (std::vector<std::string>{"c.scn", "b.scn [x=1]"}));
  EXPECT_EQ(outcome_line(o), "4 runs: 2 pass, 0 fail, 0 error, 2 empty");
  EXPECT_EQ(outcome_line(suite_outcome({run("a.scn", Verdict::Pass)})),
            "1 run: 1 pass, 0 fail, 0 error");
}

}  // namespace
}  // namespace crazysim::rt::report
