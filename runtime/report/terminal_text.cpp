#include "runtime/report/terminal_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace crazysim::rt::report {
namespace {

constexpr std::size_t kEventsShown = 5;

const char* verdict_color(Verdict v) {
  switch (v) {
    case Verdict::Pass:
      return "\033[32m";
    case Verdict::Fail:
      return "\033[31m";
    case Verdict::XFail:
      return "\033[33m";
    case Verdict::Error:
      return "\033[35m";
    case Verdict::Empty:
      return "\033[36m";
  }
  return "";
}

std::string verdict_word(Verdict v, bool upper) {
  std::string w = verdict_name(v);
  if (upper)
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::toupper(c); });
  return w;
}

std::string paint(const std::string& text, Verdict v, const TerminalStyle& s) {
  return s.color ? std::string(verdict_color(v)) + "\033[1m" + text + "\033[0m" : text;
}

bool notable(const Event& e) { return e.kind != "packet_lost" && e.kind != "retry"; }

// "name: " for a name the scenario gave (`expect up: ...`), "" for the default `lineN`,
// which the line number already says.
std::string given_name(const std::string& name) {
  bool by_line = name.rfind("line", 0) == 0 && name.size() > 4 &&
                 name.find_first_not_of("0123456789.", 4) == std::string::npos;
  return name.empty() || by_line ? "" : name + ": ";
}

}  // namespace

std::string run_line(const RunResult& r, const TerminalStyle& style) {
  std::string label = run_label(r);
  // A run that never flew (its file, or its setup, has errors): no "0.0x real time".
  if (r.verdict == Verdict::Error && r.sim_time_s == 0)
    return fmt::format("{}: {} (the scenario has errors)\n", label,
                       paint(verdict_word(r.verdict, true), r.verdict, style));
  // What was judged: "4 expectations", and for a run that judged nothing, why.
  const std::size_t n = r.expectations.size();
  std::string judged =
      n == 0 ? "no expectations" : fmt::format("{} expectation{}", n, n == 1 ? "" : "s");
  if (r.verdict == Verdict::Empty && n > 0) judged += ", none judged";
  return fmt::format("{}: {} ({}, {:.1f} s simulated in {:.2f} s, {:.1f}x real time)\n", label,
                     paint(verdict_word(r.verdict, true), r.verdict, style), judged, r.sim_time_s,
                     r.timing.wall_s, r.timing.rtf);
}

std::string detail_lines(const RunResult& r, const TerminalStyle& style) {
  bool show = style.verbose || r.verdict == Verdict::Fail || r.verdict == Verdict::Error ||
              r.verdict == Verdict::Empty;
  if (!show) return "";
  std::string out;
  for (const auto& e : r.expectations) {
    std::string line = fmt::format("  {}:{}: {:<5} {}{}", r.file, e.line,
                                   paint(verdict_word(e.verdict, false), e.verdict, style),
                                   given_name(e.name), e.text);
    if (e.margin)
      line += fmt::format("  margin {:+.3f}{}{}", *e.margin, e.unit.empty() ? "" : " ", e.unit);
    if (e.margin && e.unit == "rad")  // SI in reports; degrees too, as people write angles
      line += fmt::format(" ({:+.1f} deg)", *e.margin * 57.29577951308232);
    if (e.worst_time_s) line += fmt::format(" at {:.3f} s", *e.worst_time_s);
    if (!e.worst_drones.empty()) {
      line += " (";
      for (std::size_t i = 0; i < e.worst_drones.size(); ++i)
        line += (i ? ", " : "") + e.worst_drones[i];
      line += ")";
    }
    if (!e.note.empty()) line += "  " + e.note;
    if (e.vacuous && e.note.empty()) line += "  nothing was judged (vacuous)";
    if (e.seed_share) line += "  [this seed; judged " + share_text(*e.seed_share) + "]";
    out += line + "\n";
  }
  std::size_t shown = 0, total = 0;
  for (const auto& ev : r.events) {
    if (!notable(ev)) continue;
    ++total;
    if (shown == kEventsShown) continue;
    ++shown;
    out +=
        fmt::format("  {}: event at {:.3f} s: {}{}{}{}{}\n", r.file, ev.time_s, ev.drone,
                    ev.drone.empty() ? "" : " ", ev.kind, ev.detail.empty() ? "" : ": ", ev.detail);
  }
  if (total > shown)
    out += fmt::format("  ... {} more events (see --json or --report)\n", total - shown);
  return out;
}

std::string statistics_lines(const std::vector<SeedStatistic>& stats, const TerminalStyle& style) {
  std::string out;
  for (const auto& st : stats) {
    std::string label = st.group.empty() ? st.file : st.file + " [" + st.group + "]";
    out += fmt::format("{}:{}: {} over seeds  {}: {}{} {}\n", label, st.line,
                       paint(verdict_word(st.verdict, true), st.verdict, style), st.name, st.text,
                       st.must_fail ? " fails" : "", share_text(st.share));
    out += "  " + statistic_summary(st) + "\n";
    std::string seeds;
    int listed = 0;
    for (const auto& o : st.outcomes) {
      bool ok = o.verdict == Verdict::Pass || o.verdict == Verdict::XFail;
      if (ok && !style.verbose) continue;
      std::string detail =
          o.verdict == Verdict::Error ? "the run had errors" : margin_phrase(o.margin, st.unit);
      seeds += fmt::format("{}{} ({}{})", listed++ ? ", " : "", o.seed,
                           style.verbose ? verdict_word(o.verdict, false) + ", " : "", detail);
    }
    if (listed) out += (style.verbose ? "  seeds: " : "  unsatisfied seeds: ") + seeds + "\n";
  }
  return out;
}

std::string summary_line(const SuiteOutcome& o, const SuiteTimes& times,
                         const TerminalStyle& style) {
  int n = o.pass + o.fail + o.error + o.empty;
  const int code = o.exit_code();
  Verdict overall = code == 2                          ? Verdict::Error
                    : code == 1                        ? Verdict::Fail
                    : code == SuiteOutcome::kExitEmpty ? Verdict::Empty
                                                       : Verdict::Pass;
  std::string stats;
  if (o.stat_pass + o.stat_fail > 0)
    stats = fmt::format("; {} over seeds: {} pass, {} fail", o.stat_pass + o.stat_fail, o.stat_pass,
                        o.stat_fail);
  if (o.other_error) stats += "; errors above";
  if (!o.shard_note.empty()) stats += "; " + o.shard_note;
  if (!o.interrupted_by.empty())
    stats += fmt::format("; {} not flown (stopped by {})", o.not_flown, o.interrupted_by);
  const std::string empty = o.empty > 0 ? fmt::format(", {} empty", o.empty) : "";
  const std::string word = o.interrupted_by.empty()
                               ? paint(verdict_word(overall, true), overall, style)
                               : paint("INCOMPLETE", Verdict::Error, style);
  return fmt::format(
      "{} run{}: {} pass, {} fail, {} error{}{}; {:.1f} s simulated in {:.2f} s ({:.2f} s of "
      "runs) -> {}\n",
      n, n == 1 ? "" : "s", o.pass, o.fail, o.error, empty, stats, times.sim_s, times.elapsed_s,
      times.runs_s, word);
}

std::string empty_runs_line(const SuiteOutcome& o, const TerminalStyle& style) {
  if (o.empty_runs.empty()) return "";
  std::string list;
  for (std::size_t i = 0; i < o.empty_runs.size(); ++i) list += (i ? ", " : "") + o.empty_runs[i];
  const std::size_t n = o.empty_runs.size();
  const char* consequence = o.allow_empty ? "allowed by --allow-empty"
                            : o.exit_code() == SuiteOutcome::kExitEmpty
                                ? "exit 5 unless --allow-empty"
                                : "not a pass; the errors or failures decide the exit code";
  return fmt::format("{} {} judged nothing (no expectation, or none judged; {}): {}\n",
                     paint(std::to_string(n), Verdict::Empty, style), n == 1 ? "run" : "runs",
                     consequence, list);
}

}  // namespace crazysim::rt::report
