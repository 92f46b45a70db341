#include "runtime/report/suite_outcome.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runtime/report/seed_statistics.h"

namespace crazysim::rt::report {

SuiteOutcome suite_outcome(const std::vector<RunResult>& runs) {
  SuiteOutcome o;
  for (const auto& r : runs) {
    if (r.verdict == Verdict::Error)
      ++o.error;
    else if (r.verdict == Verdict::Fail)
      ++o.fail;
    else if (r.verdict == Verdict::Empty) {
      ++o.empty;
      o.empty_runs.push_back(run_label(r));
    } else
      ++o.pass;
  }
  for (const auto& s : seed_statistics(runs)) {
    if (s.verdict == Verdict::Fail)
      ++o.stat_fail;
    else
      ++o.stat_pass;
  }
  return o;
}

std::string outcome_line(const SuiteOutcome& o) {
  int n = o.pass + o.fail + o.error + o.empty;
  std::string line = fmt::format("{} run{}: {} pass, {} fail, {} error", n, n == 1 ? "" : "s",
                                 o.pass, o.fail, o.error);
  if (o.empty > 0) line += fmt::format(", {} empty", o.empty);
  if (o.stat_pass + o.stat_fail > 0)
    line += fmt::format("; {} over seeds: {} pass, {} fail", o.stat_pass + o.stat_fail, o.stat_pass,
                        o.stat_fail);
  return line;
}

bool write_text_file(const std::string& path, const std::string& text, std::string* error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out << text;
  if (out) out.close();
  if (!out) {
    *error = fmt::format("cannot write {}: {}", path, std::strerror(errno));
    return false;
  }
  return true;
}

bool read_text_file(const std::string& path, std::string* text, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = fmt::format("cannot read {}: {}", path, std::strerror(errno));
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

}  // namespace crazysim::rt::report
