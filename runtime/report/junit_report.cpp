#include "runtime/report/junit_report.h"

#include <fmt/format.h>

#include <pugixml.hpp>
#include <sstream>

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

// XML 1.0 has no control characters but tab, newline and carriage return (pugixml would
// write them as character references, which XML 1.0 forbids too): they are left out.
std::string xml_text(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') continue;
    out += c;
  }
  return out;
}

void set(pugi::xml_node n, const char* name, const std::string& value) {
  n.append_attribute(name).set_value(xml_text(value).c_str());
}

std::string seconds(double s) { return fmt::format("{:.3f}", s > 0 ? s : 0.0); }

pugi::xml_node text_child(pugi::xml_node parent, const char* name, const std::string& text) {
  pugi::xml_node n = parent.append_child(name);
  if (!text.empty()) n.append_child(pugi::node_pcdata).set_value(xml_text(text).c_str());
  return n;
}

void property(pugi::xml_node properties, const std::string& name, const std::string& value) {
  pugi::xml_node p = properties.append_child("property");
  set(p, "name", name);
  set(p, "value", value);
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

// A <testsuite>'s counts, set once its testcases are known (the schema wants them all).
struct Counts {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  void add(const Counts& o) {
    tests += o.tests;
    failures += o.failures;
    errors += o.errors;
    skipped += o.skipped;
  }
};

pugi::xml_node testsuite(pugi::xml_node root, const std::string& name, const std::string& file) {
  pugi::xml_node s = root.append_child("testsuite");
  set(s, "name", name);
  // Filled in by close_testsuite (attribute order: name, tests, failures, errors, skipped,
  // time, file).
  for (const char* a : {"tests", "failures", "errors", "skipped", "time"}) s.append_attribute(a);
  if (!file.empty()) set(s, "file", file);
  return s;
}

void close_testsuite(pugi::xml_node s, const Counts& c, double time_s) {
  s.attribute("tests").set_value(c.tests);
  s.attribute("failures").set_value(c.failures);
  s.attribute("errors").set_value(c.errors);
  s.attribute("skipped").set_value(c.skipped);
  s.attribute("time").set_value(seconds(time_s).c_str());
}

pugi::xml_node testcase(pugi::xml_node suite, const std::string& classname, const std::string& name,
                        const std::string& time) {
  pugi::xml_node c = suite.append_child("testcase");
  set(c, "classname", classname);
  set(c, "name", name);
  set(c, "time", time);
  return c;
}

void message_child(pugi::xml_node testcase, const char* kind, const std::string& message,
                   const char* type, const std::string& body) {
  pugi::xml_node n = text_child(testcase, kind, body);
  set(n, "message", message);
  if (type) set(n, "type", type);
}

// One <testsuite> per seed group, one <testcase> per statistical expectation.
void statistics_suites(pugi::xml_node root, const std::vector<RunResult>& runs, Counts& total) {
  std::vector<SeedStatistic> stats = seed_statistics(runs);
  for (std::size_t i = 0; i < stats.size();) {
    std::size_t j = i;
    while (j < stats.size() && stats[j].file == stats[i].file && stats[j].group == stats[i].group)
      ++j;
    const std::string cls = junit_classname(stats[i].file, stats[i].group);
    const std::string label =
        stats[i].group.empty() ? stats[i].file : stats[i].file + " [" + stats[i].group + "]";
    pugi::xml_node suite = testsuite(root, label + " (over seeds)", stats[i].file);
    pugi::xml_node props = suite.append_child("properties");
    property(props, "file", stats[i].file);
    property(props, "variant", stats[i].group);
    property(props, "seeds", std::to_string(stats[i].seeds));
    for (std::size_t k = i; k < j; ++k)
      property(props, "line " + stats[k].name, fmt::format("{}:{}", stats[k].file, stats[k].line));
    Counts c;
    for (std::size_t k = i; k < j; ++k) {
      const SeedStatistic& s = stats[k];
      ++c.tests;
      std::string seeds;
      for (const auto& o : s.outcomes)
        seeds += fmt::format("seed {} [{}]: {}, {}\n", o.seed, o.variant, verdict_text(o.verdict),
                             margin_phrase(o.margin, s.unit, 6));
      const std::string msg = statistic_summary(s);
      pugi::xml_node tc = testcase(suite, cls, s.name, seconds(0));
      if (s.verdict == Verdict::Fail) {
        ++c.failures;
        message_child(tc, "failure", msg, "fail",
                      fmt::format("{}:{}: expect {} {}\n{}\n{}", s.file, s.line, s.text,
                                  share_text(s.share), msg, seeds));
      } else if (s.verdict == Verdict::XFail) {
        ++c.skipped;
        message_child(tc, "skipped", "xfail: fails as declared; " + msg, nullptr, "");
        text_child(tc, "system-out", seeds);
      } else {
        text_child(tc, "system-out",
                   fmt::format("{}: {}\n{}", verdict_text(s.verdict), msg, seeds));
      }
    }
    close_testsuite(suite, c, 0);
    total.add(c);
    i = j;
  }
}

// A run's testsuite: its testcases, its events in system-out.
void run_suite(pugi::xml_node root, const RunResult& r, Counts& total) {
  const std::string cls = junit_classname(r);
  pugi::xml_node suite = testsuite(root, run_label(r), r.file);
  pugi::xml_node props = suite.append_child("properties");
  property(props, "file", r.file);
  property(props, "variant", r.variant);
  property(props, "seed", std::to_string(r.seed));
  property(props, "verdict", verdict_text(r.verdict));
  property(props, "sim_time_s", short_number(r.sim_time_s, 6));
  for (const auto& x : r.expectations)
    property(props, "line " + x.name, fmt::format("{}:{}", r.file, x.line));
  // Every testcase of the run is judged over the whole flight: they share its time.
  const bool run_case = r.verdict == Verdict::Error || r.expectations.empty();
  const std::size_t cases = r.expectations.size() + (run_case ? 1 : 0);
  const std::string time = seconds(r.timing.wall_s / static_cast<double>(cases ? cases : 1));
  Counts c;
  if (r.verdict == Verdict::Error) {
    const std::string message =
        r.diagnostics.empty() ? "the run could not be completed" : r.diagnostics.front().message;
    std::string body = diagnostics_text(r);
    for (const auto& ev : r.events)
      if (ev.kind == "error" || ev.kind == "timeout" || ev.kind == "internal")
        body += fmt::format("{} s {} {}: {}\n", short_number(ev.time_s, 3), ev.drone, ev.kind,
                            ev.detail);
    message_child(testcase(suite, cls, "(run)", time), "error", message, "error", body);
    ++c.tests;
    ++c.errors;
  } else if (r.expectations.empty()) {
    // Keeps a run without expectations visible in CI: skipped, it judged nothing.
    ++c.tests;
    pugi::xml_node tc = testcase(suite, cls, "(run)", time);
    if (r.verdict == Verdict::Fail) {
      ++c.failures;
      message_child(tc, "failure", "the run failed", "fail", "");
    } else if (r.verdict == Verdict::Empty) {
      ++c.skipped;
      message_child(tc, "skipped", "no expectations: nothing was judged", nullptr, "");
    }
  }
  for (const auto& x : r.expectations) {
    ++c.tests;
    pugi::xml_node tc = testcase(suite, cls, x.name, time);
    const std::string where = fmt::format("{}:{}", r.file, x.line);
    if (x.seed_share) {
      // Judged over the seeds (the statistics suite); here only this seed's outcome.
      text_child(tc, "system-out",
                 fmt::format("{}: this seed: {}; {}; judged {} as {}.{}", where,
                             verdict_text(x.verdict), failure_message(x), share_text(*x.seed_share),
                             junit_classname(r.file, seed_group(r.variant)), x.name));
    } else if (x.verdict == Verdict::Fail) {
      ++c.failures;
      const std::string msg = failure_message(x);
      message_child(tc, "failure", msg, "fail",
                    fmt::format("{}: expect {}\n{}", where, x.text, msg));
    } else if (x.verdict == Verdict::Error) {
      // Not judged (its run had errors, which its own testcase reports): never a pass.
      ++c.skipped;
      message_child(tc, "skipped", x.note.empty() ? "not judged" : x.note, nullptr, "");
    } else if (x.vacuous) {
      // Not a pass: nothing was judged (every window it looked in was empty).
      ++c.skipped;
      message_child(tc, "skipped", "nothing was judged" + (x.note.empty() ? "" : ": " + x.note),
                    nullptr, "");
    } else if (x.verdict == Verdict::XFail) {
      ++c.skipped;
      message_child(tc, "skipped", "xfail: fails as declared; " + failure_message(x), nullptr,
                    where + ": expect " + x.text);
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
  if (!out_text.empty()) text_child(suite, "system-out", out_text);
  close_testsuite(suite, c, r.timing.wall_s);
  total.add(c);
}

// A suite a signal stopped: an error CI cannot miss, naming what was not flown.
void incomplete_suite(pugi::xml_node root, const SuiteManifest& m, Counts& total) {
  pugi::xml_node suite = testsuite(root, "crazysim (incomplete)", "");
  pugi::xml_node props = suite.append_child("properties");
  property(props, "incomplete", "true");
  property(props, "signal", m.interrupted_by);
  property(props, "not_flown", std::to_string(m.not_flown.size()));
  std::string body;
  for (const auto& r : m.not_flown)
    body += r.file + (r.variant.empty() ? "" : " [" + r.variant + "]") + "\n";
  const std::size_t n = m.not_flown.size();
  message_child(
      testcase(suite, "crazysim", "(suite)", seconds(0)), "error",
      fmt::format("incomplete: stopped by {}; {} run{} not flown",
                  m.interrupted_by.empty() ? "a signal" : m.interrupted_by, n, n == 1 ? "" : "s"),
      "incomplete", body);
  Counts c;
  c.tests = 1;
  c.errors = 1;
  close_testsuite(suite, c, 0);
  total.add(c);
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

std::string junit_report(const std::vector<RunResult>& runs, const SuiteManifest* suite) {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("testsuites");
  set(root, "name", "crazysim");
  // Jenkins' schema has no "skipped" here: the testsuites carry theirs.
  for (const char* a : {"tests", "failures", "errors", "time"}) root.append_attribute(a);
  Counts total;
  double wall = 0;
  for (std::size_t i : report_order(runs)) {
    run_suite(root, runs[i], total);
    wall += runs[i].timing.wall_s;
  }
  statistics_suites(root, runs, total);
  if (suite && suite->incomplete) incomplete_suite(root, *suite, total);
  root.attribute("tests").set_value(total.tests);
  root.attribute("failures").set_value(total.failures);
  root.attribute("errors").set_value(total.errors);
  root.attribute("time").set_value(seconds(wall).c_str());
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
  return out.str();
}

}  // namespace crazysim::rt::report
