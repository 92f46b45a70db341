// The JUnit XML report (`--junit`), written with pugixml, valid against Jenkins' xunit
// schema (tests/cli/data/jenkins-junit.xsd, from the xunit plugin's junit-10.xsd) and read
// by GitLab: one <testsuite> per run (its `file` attribute and properties: file, variant,
// seed, verdict, sim_time_s, and "line NAME" = FILE:LINE per expectation, since a testcase
// may carry no file or line), one <testcase> per expectation (classname from the file and
// variant, name from the expectation; time = the run's wall time shared equally by its
// testcases, so that they add up to the run's), a <failure> carrying the margin and worst
// time (and FILE:LINE) of a failed one, an <error> testcase for a run that could not be
// checked, <skipped> for an expected failure (xfail), a vacuous expectation and a run that
// judged nothing. A statistical expectation (`in P % of seeds`) is judged over its seeds:
// in each run its testcase only tells that seed's outcome (never a failure), and one more
// <testsuite> per seed group holds one <testcase> per statistical expectation (classname
// from the file and the variant without the seed, name from the expectation: stable as
// seeds are added; time 0, its runs' time is counted in theirs) with the count and every
// seed's outcome. An incomplete suite (a signal stopped it) gets one more testsuite,
// "crazysim (incomplete)", whose testcase is an <error> listing the runs not flown.
// Only the "time" attributes (wall time) vary between machines.
#pragma once

#include <string>
#include <vector>

#include "runtime/report/suite_manifest.h"
#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

// The XML text, runs in report order; with an incomplete manifest, the error saying so.
std::string junit_report(const std::vector<RunResult>& runs, const SuiteManifest* suite = nullptr);

// The JUnit classname of a run: its path without ".scn", '/' -> '.', plus "[variant]".
std::string junit_classname(const RunResult& run);

// The same for a file and a variant (a seed group's classname: the variant without its seed).
std::string junit_classname(const std::string& file, const std::string& variant);

}  // namespace crazysim::rt::report
