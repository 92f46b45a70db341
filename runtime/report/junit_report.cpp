#include "runtime/report/junit_report.h"

#include <fmt/format.h>

#include "runtime/report/markup.h"
#include "runtime/report/run_order.h"
#include "runtime/report/seed_statistics.h"
#include "runtime/report/verdict_text.h"

namespace crazysim::rt::report {
namespace {

constexpr std::size_t kMaxEventsShown = 50;

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

// "margin -0.032 m at 4.2 s (cf2, cf3)" or "no margin (not a single comparison)".
std::string failure_message(const ExpectationResult& e) {
  std::string m =
      e.margin ? "margin " + short_number(*e.margin, 6) + (e.unit.empty() ? "" : " " + e.unit)
               : "failed (no single-comparison margin)";
  if (e.worst_time_s) m += " at " + short_number(*e.worst_time_s, 3) + " s";
  if (!e.worst_drones.empty()) m += " (" + join(e.worst_drones, ", ") + ")";
  if (!e.note.empty()) m = e.note;
  return m;
}

std::string diagnostics_text(const RunResult& r) {
  std::string out;
  for (const auto& d : r.diagnostics) {
    const char* sev = d.severity == dsl::Diagnostic::Severity::Error     ? "error"
                      : d.severity == dsl::Diagnostic::Severity::Warning ? "warning"
                                                                         : "note";
    out += fmt::format("{}:{}:{}: {}: {}\n", d.file, d.where.line, d.where.col, sev, d.message);
    if (!d.help.empty()) out += "  help: " + d.help + "\n";
  }
  return out;
}

// One <testsuite> per seed group, one <testcase> per statistical expectation.
std::string statistics_suites(const std::vector<RunResult>& runs, int& tests, int& failures) {
  std::string out;
  std::vector<SeedStatistic> stats = seed_statistics(runs);
  for (std::size_t i = 0; i < stats.size();) {
    std::size_t j = i;
    while (j < stats.size() && stats[j].file == stats[i].file && stats[j].group == stats[i].group)
      ++j;
    const std::string cls = escape_xml(junit_classname(stats[i].file, stats[i].group));
    int t = 0, f = 0;
    std::string cases;
    for (std::size_t k = i; k < j; ++k) {
      const SeedStatistic& s = stats[k];
      ++t;
      std::string seeds;
      for (const auto& o : s.outcomes)
        seeds += fmt::format("seed {} [{}]: {}, {}\n", o.seed, o.variant, verdict_text(o.verdict),
                             margin_phrase(o.margin, s.unit, 6));
      std::string msg = statistic_summary(s);
      cases += fmt::format(
          "    <testcase classname=\"{}\" name=\"{}\" file=\"{}\" line=\"{}\" time=\"0\">\n", cls,
          escape_xml(s.name), escape_xml(s.file), s.line);
      if (s.verdict == Verdict::Fail) {
        ++f;
        cases += fmt::format(
            "      <failure message=\"{}\" type=\"fail\">{}:{}: expect {} {}\n{}\n{}</failure>\n",
            escape_xml(msg), escape_xml(s.file), s.line, escape_xml(s.text),
            escape_xml(share_text(s.share)), escape_xml(msg), escape_xml(seeds));
      } else {
        cases += fmt::format("      <system-out>{}: {}\n{}</system-out>\n", verdict_text(s.verdict),
                             escape_xml(msg), escape_xml(seeds));
      }
      cases += "    </testcase>\n";
    }
    const std::string label =
        stats[i].group.empty() ? stats[i].file : stats[i].file + " [" + stats[i].group + "]";
    out += fmt::format(
        "  <testsuite name=\"{} (over seeds)\" tests=\"{}\" failures=\"{}\" errors=\"0\" "
        "skipped=\"0\" time=\"0\">\n"
        "    <properties>\n"
        "      <property name=\"file\" value=\"{}\"/>\n"
        "      <property name=\"variant\" value=\"{}\"/>\n"
        "      <property name=\"seeds\" value=\"{}\"/>\n"
        "    </properties>\n{}  </testsuite>\n",
        escape_xml(label), t, f, escape_xml(stats[i].file), escape_xml(stats[i].group),
        stats[i].seeds, cases);
    tests += t;
    failures += f;
    i = j;
  }
  return out;
}

}  // namespace

std::string junit_classname(const RunResult& run) { return junit_classname(run.file, run.variant); }

std::string junit_classname(const std::string& file, const std::string& variant) {
  std::string path = file;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".scn") == 0)
    path.resize(path.size() - 4);
  while (path.rfind("./", 0) == 0) path.erase(0, 2);
  for (char& c : path)
    if (c == '/' || c == '\\') c = '.';
  return variant.empty() ? path : path + "[" + variant + "]";
}

std::string junit_report(const std::vector<RunResult>& runs) {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  double wall = 0;
  std::string suites;
  for (std::size_t i : report_order(runs)) {
    const RunResult& r = runs[i];
    const std::string cls = escape_xml(junit_classname(r));
    int t = 0, f = 0, e = 0, s = 0;
    std::string cases;
    if (r.verdict == Verdict::Error) {
      std::string message =
          r.diagnostics.empty() ? "the run could not be completed" : r.diagnostics.front().message;
      std::string body = diagnostics_text(r);
      for (const auto& ev : r.events)
        if (ev.kind == "error" || ev.kind == "timeout" || ev.kind == "internal")
          body += fmt::format("{} s {} {}: {}\n", short_number(ev.time_s, 3), ev.drone, ev.kind,
                              ev.detail);
      cases += fmt::format(
          "    <testcase classname=\"{}\" name=\"(run)\" file=\"{}\" time=\"0\">\n"
          "      <error message=\"{}\" type=\"error\">{}</error>\n    </testcase>\n",
          cls, escape_xml(r.file), escape_xml(message), escape_xml(body));
      ++t;
      ++e;
    }
    if (r.verdict != Verdict::Error && r.expectations.empty()) {
      // Keeps a run without expectations visible in CI: skipped, it judged nothing.
      ++t;
      std::string body = "/>";
      if (r.verdict == Verdict::Fail) {
        ++f;
        body = ">\n      <failure message=\"the run failed\" type=\"fail\"/>\n    </testcase>";
      } else if (r.verdict == Verdict::Empty) {
        ++s;
        body =
            ">\n      <skipped message=\"no expectations: nothing was judged\"/>\n    </testcase>";
      }
      cases +=
          fmt::format("    <testcase classname=\"{}\" name=\"(run)\" file=\"{}\" time=\"0\"{}\n",
                      cls, escape_xml(r.file), body);
    }
    for (const auto& x : r.expectations) {
      ++t;
      std::string head = fmt::format(
          "    <testcase classname=\"{}\" name=\"{}\" file=\"{}\" line=\"{}\" time=\"0\"", cls,
          escape_xml(x.name), escape_xml(r.file), x.line);
      if (x.seed_share) {
        // Judged over the seeds (the statistics suite); here only this seed's outcome.
        cases +=
            head + ">\n" +
            fmt::format("      <system-out>this seed: {}; {}; judged {} as {}.{}</system-out>\n",
                        verdict_text(x.verdict), escape_xml(failure_message(x)),
                        escape_xml(share_text(*x.seed_share)),
                        escape_xml(junit_classname(r.file, seed_group(r.variant))),
                        escape_xml(x.name)) +
            "    </testcase>\n";
      } else if (x.verdict == Verdict::Fail) {
        ++f;
        std::string msg = failure_message(x);
        cases +=
            head + ">\n" +
            fmt::format(
                "      <failure message=\"{}\" type=\"fail\">{}:{}: expect {}\n{}</failure>\n",
                escape_xml(msg), escape_xml(r.file), x.line, escape_xml(x.text), escape_xml(msg)) +
            "    </testcase>\n";
      } else if (x.verdict == Verdict::Error) {
        // Not judged (the run's error is its own testcase above): never a passing testcase.
        ++s;
        cases += head + ">\n" +
                 fmt::format("      <skipped message=\"{}\"/>\n",
                             escape_xml(x.note.empty() ? "not judged" : x.note)) +
                 "    </testcase>\n";
      } else if (x.vacuous) {
        // Not a pass: nothing was judged (every window it looked in was empty).
        ++s;
        cases += head + ">\n" +
                 fmt::format("      <skipped message=\"nothing was judged{}\"/>\n",
                             x.note.empty() ? "" : ": " + escape_xml(x.note)) +
                 "    </testcase>\n";
      } else if (x.verdict == Verdict::XFail) {
        cases += head + ">\n" +
                 fmt::format("      <system-out>xfail: fails as declared; {}</system-out>\n",
                             escape_xml(failure_message(x))) +
                 "    </testcase>\n";
      } else {
        cases += head + "/>\n";
      }
    }
    std::string out_text;
    for (std::size_t k = 0; k < r.events.size() && k < kMaxEventsShown; ++k) {
      const Event& ev = r.events[k];
      out_text += fmt::format("{} s {}{}{}: {}\n", short_number(ev.time_s, 3), ev.drone,
                              ev.drone.empty() ? "" : " ", ev.kind, ev.detail);
    }
    if (r.events.size() > kMaxEventsShown)
      out_text += fmt::format("... {} more events\n", r.events.size() - kMaxEventsShown);
    suites += fmt::format(
        "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" "
        "time=\"{:.3f}\">\n"
        "    <properties>\n"
        "      <property name=\"file\" value=\"{}\"/>\n"
        "      <property name=\"variant\" value=\"{}\"/>\n"
        "      <property name=\"seed\" value=\"{}\"/>\n"
        "      <property name=\"verdict\" value=\"{}\"/>\n"
        "      <property name=\"sim_time_s\" value=\"{}\"/>\n"
        "    </properties>\n{}",
        escape_xml(run_label(r)), t, f, e, s, r.timing.wall_s, escape_xml(r.file),
        escape_xml(r.variant), r.seed, verdict_text(r.verdict), short_number(r.sim_time_s, 6),
        cases);
    if (!out_text.empty()) suites += "    <system-out>" + escape_xml(out_text) + "</system-out>\n";
    suites += "  </testsuite>\n";
    tests += t;
    failures += f;
    errors += e;
    skipped += s;
    wall += r.timing.wall_s;
  }
  suites += statistics_suites(runs, tests, failures);
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"crazysim\" tests=\"{}\" failures=\"{}\" errors=\"{}\"{} "
      "time=\"{:.3f}\">\n"
      "{}</testsuites>\n",
      tests, failures, errors, skipped > 0 ? fmt::format(" skipped=\"{}\"", skipped) : "", wall,
      suites);
}

}  // namespace crazysim::rt::report
