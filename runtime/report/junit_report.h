// The JUnit XML report (`--junit`): one <testsuite> per run, one <testcase> per
// expectation (classname from the file and variant, name from the expectation), a
// <failure> carrying the margin and worst time of a failed one, an <error> testcase for a
// run that could not be checked. A statistical expectation (`in P % of seeds`) is judged
// over its seeds: in each run its testcase only tells that seed's outcome (never a
// failure), and one more <testsuite> per seed group holds one <testcase> per statistical
// expectation (classname from the file and the variant without the seed, name from the
// expectation: stable as seeds are added) with the count and every seed's outcome.
// Readable by Jenkins, GitLab, GitHub annotations and
// junit2html. Only the "time" attributes (wall time) vary between machines.
#pragma once

#include <string>
#include <vector>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

// The XML text, runs in report order.
std::string junit_report(const std::vector<RunResult>& runs);

// The JUnit classname of a run: its path without ".scn", '/' -> '.', plus "[variant]".
std::string junit_classname(const RunResult& run);

// The same for a file and a variant (a seed group's classname: the variant without its seed).
std::string junit_classname(const std::string& file, const std::string& variant);

}  // namespace crazysim::rt::report
