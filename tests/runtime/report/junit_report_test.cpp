#include "runtime/report/junit_report.h"

#include <gtest/gtest.h>

#include <regex>

#include "tests/runtime/report/sample_run.h"

namespace crazysim::rt::report {
namespace {

using testing::broken_run;
using testing::sample_run;
using testing::seed_sweep_runs;

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = 0; (p = s.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}

// An expectation that was not judged (its run had errors) is never a passing testcase.
TEST(JunitReport, ANotJudgedExpectationIsSkippedBesideTheRunsError) {
  RunResult r = sample_run();
  r.verdict = Verdict::Error;
  dsl::Diagnostic d;
  d.file = r.file;
  d.message = "the firmware has no writable param `posCtlPid.xkp`";
  r.diagnostics.push_back(d);
  for (auto& e : r.expectations) withdraw_verdict(e, "not judged: the run had errors");
  const std::string x = junit_report({r});
  EXPECT_EQ(count(x, "<error "), 1) << x;
  EXPECT_EQ(count(x, "<skipped message=\"not judged: the run had errors\""),
            static_cast<int>(r.expectations.size()))
      << x;
  EXPECT_EQ(count(x, "<failure "), 0) << x;
  std::regex passing("<testcase [^>]*/>");  // a testcase with no child is a pass
  EXPECT_FALSE(std::regex_search(x, passing)) << x;
}

TEST(JunitReport, OneTestcasePerExpectationWithFailureDetails) {
  std::string x = junit_report({sample_run()});
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites ", 0), 0u);
  EXPECT_NE(x.find("<testsuites name=\"crazysim\" tests=\"3\" failures=\"1\" errors=\"0\""),
            std::string::npos);
  EXPECT_EQ(count(x, "<testcase "), 3);
  EXPECT_EQ(count(x, "<failure "), 1);
  // Jenkins' schema has no file or line on a testcase: the file is the testsuite's, each
  // expectation's line a property, and both in the failure's text.
  EXPECT_NE(x.find("<testcase classname=\"scenarios.circle\" name=\"apart\" time=\""),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<property name=\"line apart\" value=\"scenarios/circle.scn:12\" />"),
            std::string::npos);
  EXPECT_NE(x.find("errors=\"0\" skipped=\"1\" time=\"1.235\" file=\"scenarios/circle.scn\">"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("message=\"margin -0.042123 m at 4.2 s (cf1, cf2)\""), std::string::npos) << x;
  EXPECT_NE(x.find(">scenarios/circle.scn:12: expect separation(cf) &gt;= 0.3 m\n"),
            std::string::npos);
  EXPECT_NE(x.find("x &lt; y &amp; \"z\""), std::string::npos);  // escaped event detail
  EXPECT_EQ(count(x, "<testsuite "), count(x, "</testsuite>"));
  std::regex self_closing("<testcase [^>]*/>");
  auto closed =
      std::distance(std::sregex_iterator(x.begin(), x.end(), self_closing), std::sregex_iterator());
  EXPECT_EQ(count(x, "<testcase "), count(x, "</testcase>") + closed);
}

TEST(JunitReport, ARunWithErrorsIsAnErrorTestcase) {
  std::string x = junit_report({broken_run()});
  EXPECT_NE(x.find("tests=\"1\" failures=\"0\" errors=\"1\""), std::string::npos);
  EXPECT_NE(x.find("name=\"(run)\""), std::string::npos);
  EXPECT_NE(x.find("<error message=\"unknown unit 'mx'\" type=\"error\">scenarios/broken.scn:3:9: "
                   "error: unknown unit 'mx'"),
            std::string::npos)
      << x;
}

TEST(JunitReport, VariantsAreSeparateSuitesInReportOrder) {
  std::string x =
      junit_report({sample_run("a.scn", "latency=100ms"), sample_run("a.scn", "latency=20ms")});
  std::size_t a = x.find("classname=\"a[latency=20ms]\""),
              b = x.find("classname=\"a[latency=100ms]\"");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(a, b);
  EXPECT_EQ(junit_classname(sample_run("./tests/x.scn")), "tests.x");
}

TEST(JunitReport, OnlyTimeAttributesDependOnWallTime) {
  RunResult a = sample_run(), b = sample_run();
  b.timing.wall_s = 99;
  std::regex time_attr("time=\"[0-9.]+\"");
  EXPECT_EQ(std::regex_replace(junit_report({a}), time_attr, ""),
            std::regex_replace(junit_report({b}), time_attr, ""));
}

// A statistical expectation: one testcase over the seeds (classname without the seed,
// so its id stays when seeds are added), and the per-seed testcases never fail.
TEST(JunitReport, OneTestcasePerStatisticalExpectation) {
  std::string xml = junit_report(seed_sweep_runs());
  EXPECT_NE(xml.find("<testsuite name=\"scenarios/gust.scn (over seeds)\" tests=\"1\" "
                     "failures=\"1\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"scenarios.gust\" name=\"low\" time=\"0.000\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<property name=\"line low\" value=\"scenarios/gust.scn:13\" />"),
            std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"2 of 3 seeds satisfy it (3 needed, in 95 % of seeds); "
                     "worst margin -0.05 m (seed 2), median margin 0.1 m\""),
            std::string::npos);
  EXPECT_NE(xml.find("seed 2 [seed=2]: fail, margin -0.05 m"), std::string::npos);
  EXPECT_NE(xml.find("this seed: fail"), std::string::npos);
  // 3 runs x 2 expectations + 1 over the seeds; the only failure is over the seeds.
  EXPECT_NE(xml.find("<testsuites name=\"crazysim\" tests=\"7\" failures=\"1\" errors=\"0\""),
            std::string::npos);
  EXPECT_EQ(count(xml, "<failure"), 1);
}

// Nothing judged is no pass in CI either: skipped, the run and each vacuous expectation.
TEST(JunitReport, EmptyRunsAndVacuousExpectationsAreSkipped) {
  RunResult none = sample_run("s/none.scn");
  none.verdict = Verdict::Empty;
  none.expectations.clear();
  RunResult vacuous = sample_run("s/vacuous.scn");
  vacuous.verdict = Verdict::Pass;
  vacuous.expectations.resize(2);
  vacuous.expectations[1].verdict = Verdict::Pass;
  vacuous.expectations[1].vacuous = true;
  vacuous.expectations[0].verdict = Verdict::Pass;
  std::string x = junit_report({none, vacuous});
  // Jenkins' schema has no "skipped" on <testsuites>: the testsuites count them.
  EXPECT_NE(x.find("<testsuites name=\"crazysim\" tests=\"3\" failures=\"0\" errors=\"0\" time="),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("tests=\"1\" failures=\"0\" errors=\"0\" skipped=\"1\""), std::string::npos);
  EXPECT_NE(x.find("name=\"(run)\" time=\"1.235\">\n      <skipped "
                   "message=\"no expectations: nothing was judged\" />"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<property name=\"verdict\" value=\"empty\" />"), std::string::npos);
  EXPECT_NE(
      x.find("name=\"low\" time=\"0.617\">\n      <skipped message=\"nothing was judged\" />"),
      std::string::npos)
      << x;
}

// Each testcase of a run has a real time: the run's wall time shared by its testcases, so
// that they add up to the run's (the testsuite's time); an expected failure is <skipped>.
TEST(JunitReport, TestcasesShareTheRunsTimeAndXfailIsSkipped) {
  RunResult r = sample_run();
  r.timing.wall_s = 0.9;
  std::string x = junit_report({r});
  EXPECT_EQ(count(x, "time=\"0.300\""), 3) << x;
  EXPECT_NE(x.find("<testsuite name=\"scenarios/circle.scn\" tests=\"3\" failures=\"1\" "
                   "errors=\"0\" skipped=\"1\" time=\"0.900\""),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("name=\"crashes\" time=\"0.300\">\n      <skipped message=\"xfail: fails as "
                   "declared; failed (no single-comparison margin)"),
            std::string::npos)
      << x;
  EXPECT_EQ(x.find("<system-out>xfail"), std::string::npos);
}

// A suite a signal stopped says so in CI: an error testcase listing the runs not flown.
TEST(JunitReport, AnIncompleteSuiteIsAnError) {
  SuiteManifest m;
  m.incomplete = true;
  m.interrupted_by = "SIGTERM";
  m.not_flown = {{"s/b.scn", "x=1", 3}, {"s/c.scn", "", 3}};
  std::string x = junit_report({sample_run()}, &m);
  EXPECT_NE(x.find("<testsuites name=\"crazysim\" tests=\"4\" failures=\"1\" errors=\"1\""),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<property name=\"incomplete\" value=\"true\" />"), std::string::npos);
  EXPECT_NE(x.find("<error message=\"incomplete: stopped by SIGTERM; 2 runs not flown\" "
                   "type=\"incomplete\">s/b.scn [x=1]\ns/c.scn\n</error>"),
            std::string::npos)
      << x;
  m.incomplete = false;
  EXPECT_EQ(junit_report({sample_run()}, &m).find("incomplete"), std::string::npos);
}

// XML 1.0 has no control characters (a drone's console may print them): left out.
TEST(JunitReport, ControlCharactersAreLeftOut) {
  RunResult r = sample_run();
  r.events[1].detail = "bell\a and nul-free \x01 text";
  std::string x = junit_report({r});
  EXPECT_NE(x.find("bell and nul-free  text"), std::string::npos) << x;
}

}  // namespace
}  // namespace crazysim::rt::report
