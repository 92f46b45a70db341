#include "runtime/cli/check_terminal.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace crazysim::cli {
namespace {

constexpr std::size_t kEventsShown = 5;

const char* verdict_color(rt::Verdict v) {
  switch (v) {
    case rt::Verdict::Pass:
      return "\033[32m";
    case rt::Verdict::Fail:
      return "\033[31m";
    case rt::Verdict::XFail:
      return "\033[33m";
    case rt::Verdict::Error:
      return "\033[35m";
  }
  return "";
}

std::string verdict_word(rt::Verdict v, bool upper) {
  std::string w = v == rt::Verdict::Pass    ? "pass"
                  : v == rt::Verdict::Fail  ? "fail"
                  : v == rt::Verdict::XFail ? "xfail"
                                            : "error";
  if (upper)
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::toupper(c); });
  return w;
}

std::string paint(const std::string& text, rt::Verdict v, const TerminalStyle& s) {
  return s.color ? std::string(verdict_color(v)) + "\033[1m" + text + "\033[0m" : text;
}

bool notable(const rt::Event& e) { return e.kind != "packet_lost" && e.kind != "retry"; }

}  // namespace

std::string run_line(const rt::RunResult& r, const TerminalStyle& style) {
  std::string label = r.variant.empty() ? r.file : r.file + " [" + r.variant + "]";
  return fmt::format(
      "{}: {} ({} expectation{}, {:.1f} s simulated in {:.2f} s, {:.1f}x real time)\n", label,
      paint(verdict_word(r.verdict, true), r.verdict, style), r.expectations.size(),
      r.expectations.size() == 1 ? "" : "s", r.sim_time_s, r.timing.wall_s, r.timing.rtf);
}

std::string detail_lines(const rt::RunResult& r, const TerminalStyle& style) {
  bool show = style.verbose || r.verdict == rt::Verdict::Fail || r.verdict == rt::Verdict::Error;
  if (!show) return "";
  std::string out;
  for (const auto& e : r.expectations) {
    std::string line = fmt::format("  {}:{}: {:<5} {}", r.file, e.line,
                                   paint(verdict_word(e.verdict, false), e.verdict, style), e.text);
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
    if (e.seed_share) line += "  [this seed; judged " + rt::report::share_text(*e.seed_share) + "]";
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

std::string statistics_lines(const std::vector<rt::report::SeedStatistic>& stats,
                             const TerminalStyle& style) {
  std::string out;
  for (const auto& st : stats) {
    std::string label = st.group.empty() ? st.file : st.file + " [" + st.group + "]";
    out += fmt::format("{}:{}: {} over seeds  {}: {}{} {}\n", label, st.line,
                       paint(verdict_word(st.verdict, true), st.verdict, style), st.name, st.text,
                       st.must_fail ? " fails" : "", rt::report::share_text(st.share));
    out += "  " + rt::report::statistic_summary(st) + "\n";
    std::string seeds;
    int listed = 0;
    for (const auto& o : st.outcomes) {
      bool ok = o.verdict == rt::Verdict::Pass || o.verdict == rt::Verdict::XFail;
      if (ok && !style.verbose) continue;
      std::string detail = o.verdict == rt::Verdict::Error
                               ? "the run had errors"
                               : rt::report::margin_phrase(o.margin, st.unit);
      seeds += fmt::format("{}{} ({}{})", listed++ ? ", " : "", o.seed,
                           style.verbose ? verdict_word(o.verdict, false) + ", " : "", detail);
    }
    if (listed) out += (style.verbose ? "  seeds: " : "  unsatisfied seeds: ") + seeds + "\n";
  }
  return out;
}

std::string summary_line(int pass, int fail, int error, double sim_s, double wall_s,
                         const TerminalStyle& style) {
  rt::report::SuiteOutcome o;
  o.pass = pass;
  o.fail = fail;
  o.error = error;
  return summary_line(o, sim_s, wall_s, style);
}

std::string summary_line(const rt::report::SuiteOutcome& o, double sim_s, double wall_s,
                         const TerminalStyle& style) {
  int n = o.pass + o.fail + o.error;
  rt::Verdict overall = o.error                   ? rt::Verdict::Error
                        : (o.fail || o.stat_fail) ? rt::Verdict::Fail
                                                  : rt::Verdict::Pass;
  std::string stats;
  if (o.stat_pass + o.stat_fail > 0)
    stats = fmt::format("; {} over seeds: {} pass, {} fail", o.stat_pass + o.stat_fail, o.stat_pass,
                        o.stat_fail);
  return fmt::format(
      "{} run{}: {} pass, {} fail, {} error{}; {:.1f} s simulated in {:.2f} s -> {}\n", n,
      n == 1 ? "" : "s", o.pass, o.fail, o.error, stats, sim_s, wall_s,
      paint(verdict_word(overall, true), overall, style));
}

ProgressBar::ProgressBar(std::FILE* out, int runs, double total_sim_s)
    : out_(out), runs_(runs), total_sim_s_(total_sim_s), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::advance(double sim_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  sim_s_ += sim_s;
  auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  draw_locked();
}

void ProgressBar::run_done() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  draw_locked();
}

void ProgressBar::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!drawn_) return;
  std::fputs("\r\033[2K", out_);
  std::fflush(out_);
  drawn_ = false;
}

void ProgressBar::draw_locked() {
  constexpr int kWidth = 30;
  double share = total_sim_s_ > 0 ? std::min(1.0, sim_s_ / total_sim_s_) : 0;
  int filled = static_cast<int>(share * kWidth + 0.5);
  auto now = std::chrono::steady_clock::now();
  double wall = std::chrono::duration<double>(now - start_).count();
  std::string bar(filled, '#');
  bar += std::string(kWidth - filled, '-');
  fmt::print(out_, "\r\033[2K[{}] {}/{} runs  {:.1f}/{:.1f} s simulated  {:.1f}x real time", bar,
             done_, runs_, sim_s_, total_sim_s_, wall > 0 ? sim_s_ / wall : 0.0);
  std::fflush(out_);
  drawn_ = true;
  last_draw_ = now;
}

}  // namespace crazysim::cli
