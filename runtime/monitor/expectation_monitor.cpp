#include "runtime/monitor/expectation_monitor.h"

#include <fmt/format.h>

#include <cmath>

#include "runtime/monitor/formula_program.h"

namespace crazysim::rt {
namespace {

const char* signal_word(dsl::SignalKind k) {
  using K = dsl::SignalKind;
  switch (k) {
    case K::Altitude:
      return "altitude";
    case K::Speed:
      return "speed";
    case K::VerticalSpeed:
      return "vertical_speed";
    case K::HorizontalSpeed:
      return "horizontal_speed";
    case K::Acceleration:
      return "acceleration";
    case K::Tilt:
      return "tilt";
    case K::Yaw:
      return "yaw";
    case K::TrackingError:
      return "tracking_error";
    case K::EstimatorError:
      return "estimator_error";
    case K::Battery:
      return "battery";
    case K::Distance:
      return "distance";
    case K::DistanceTo:
      return "distance_to";
    case K::Clearance:
      return "clearance";
    case K::TouchdownSpeed:
      return "touchdown_speed";
    case K::Log:
      return "log";
    case K::Param:
      return "param";
    case K::Latency:
      return "latency";
    case K::Loss:
      return "loss";
    case K::Separation:
      return "separation";
    case K::HorizontalSeparation:
      return "horizontal_separation";
    case K::VerticalSeparation:
      return "vertical_separation";
    case K::Landed:
      return "landed";
    case K::Crashed:
      return "crashed";
    case K::Flying:
      return "flying";
    case K::Inside:
      return "inside";
    case K::Outside:
      return "outside";
  }
  return "?";
}

// Why a signal can have no value, for the note.
std::string why_no_value(const dsl::Signal& s) {
  using K = dsl::SignalKind;
  switch (s.kind) {
    case K::TrackingError:
      return " (tracking_error needs a follow or a high-level command in flight)";
    case K::TouchdownSpeed:
      return " (before the drone's first touchdown)";
    case K::Latency:
      return " (before the first packet reached the drone)";
    case K::Acceleration:
      return " (at the first instant)";
    case K::Log:
    case K::Param:
      return " (the drone's firmware has no `" + s.name + "`)";
    default:
      return "";
  }
}

void collect_variables(const dsl::Formula& f, ObservedVariables& out) {
  using K = dsl::SignalKind;
  if ((f.kind == dsl::Formula::Kind::Compare || f.kind == dsl::Formula::Kind::Bool) &&
      (f.signal.kind == K::Log || f.signal.kind == K::Param)) {
    const ObservedVariable v{f.signal.name, f.signal.kind == K::Param};
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  for (const auto& c : f.children)
    if (c) collect_variables(*c, out);
  if (f.anchor) collect_variables(*f.anchor, out);
}

}  // namespace

ExpectationMonitor::ExpectationMonitor(const dsl::Expectation& expectation, dsl::SimTime run_end,
                                       const std::vector<std::string>& drone_names,
                                       const ObservedVariables& observed)
    : program_(std::make_unique<FormulaProgram>(expectation, run_end, observed)),
      exp_(&expectation),
      names_(drone_names) {}

ExpectationMonitor::~ExpectationMonitor() = default;
ExpectationMonitor::ExpectationMonitor(ExpectationMonitor&&) noexcept = default;
ExpectationMonitor& ExpectationMonitor::operator=(ExpectationMonitor&&) noexcept = default;

const std::string& ExpectationMonitor::problem() const { return program_->problem(); }

void ExpectationMonitor::observe(dsl::SimTime t, const std::vector<DroneObservation>& drones) {
  program_->observe(t, drones);
}

ExpectationResult ExpectationMonitor::result() const {
  const dsl::Expectation& e = *exp_;
  ExpectationResult r;
  r.name = e.name;
  r.line = e.where.line;
  r.text = e.text;
  r.seed_share = e.seed_share;
  r.must_fail = e.must_fail;
  r.margin_trace = program_->margin_trace();
  if (!program_->problem().empty()) {
    r.verdict = Verdict::Error;
    r.note = program_->problem();
    return r;
  }
  const Robustness v = program_->evaluate();
  r.unit = program_->unit();
  r.robustness = v.r;
  r.zero_holds = v.s > 0;
  r.no_value = (v.flags & Robustness::kNoValue) != 0;
  r.vacuous = (v.flags & Robustness::kVacuous) != 0;
  const bool held = v.holds();
  if (program_->has_margin() && std::isfinite(v.r)) r.margin = v.r;
  r.worst_time_s = dsl::time_to_seconds(static_cast<dsl::SimTime>(v.tick) * FormulaProgram::kTick);
  auto name = [&](int i) {
    return i >= 0 && i < static_cast<int>(names_.size()) ? names_[static_cast<std::size_t>(i)]
                                                         : std::string("?");
  };
  if (v.a >= 0) r.worst_drones.push_back(name(v.a));
  if (v.b >= 0) r.worst_drones.push_back(name(v.b));
  if (r.no_value && v.atom >= 0) {
    const dsl::Signal& s = program_->atom(v.atom).signal;
    r.note = fmt::format("no value: {}{} at {:.3f} s{}", signal_word(s.kind),
                         v.a >= 0 ? " of " + name(v.a) : std::string(), *r.worst_time_s,
                         why_no_value(s));
  } else if (r.vacuous) {
    r.note = program_->ticks_observed() == 0
                 ? "never judged: nothing was observed"
                 : "never judged: its window was empty (the event never happened, or the run "
                   "ended before the window opened)";
    r.worst_time_s.reset();
  }
  if (e.must_fail)
    // A failure that came from a missing value was never shown: not the failure expected.
    r.verdict = held || r.no_value ? Verdict::Fail : Verdict::XFail;
  else
    r.verdict = held ? Verdict::Pass : Verdict::Fail;
  return r;
}

namespace {

bool formula_reads(const dsl::Formula& f, dsl::SignalKind kind) {
  if ((f.kind == dsl::Formula::Kind::Compare || f.kind == dsl::Formula::Kind::Bool) &&
      f.signal.kind == kind)
    return true;
  for (const auto& c : f.children)
    if (c && formula_reads(*c, kind)) return true;
  return f.anchor && formula_reads(*f.anchor, kind);
}

}  // namespace

bool reads_signal(const std::vector<dsl::Expectation>& expectations, dsl::SignalKind kind) {
  for (const auto& e : expectations)
    if (e.formula && formula_reads(*e.formula, kind)) return true;
  return false;
}

ObservedVariables observed_variables(const std::vector<dsl::Expectation>& expectations) {
  ObservedVariables out;
  for (const auto& e : expectations)
    if (e.formula) collect_variables(*e.formula, out);
  return out;
}

}  // namespace crazysim::rt
