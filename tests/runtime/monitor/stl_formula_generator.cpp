// The random expectation generator of the differential test.
#include "tests/runtime/monitor/stl_formula_generator.h"

#include <algorithm>
#include <cmath>

#include "tests/runtime/monitor/stl_formula_build.h"

namespace crazysim::rt::stl_ref {

namespace {
using namespace stl_build;
using Kind = dsl::Formula::Kind;
using SK = dsl::SignalKind;
constexpr int kMaxVariables = 3;

const SK kNumericSignals[] = {
    SK::Altitude,          SK::Speed,          SK::VerticalSpeed, SK::HorizontalSpeed,
    SK::Acceleration,      SK::Tilt,           SK::Yaw,           SK::TrackingError,
    SK::EstimatorError,    SK::Battery,        SK::Distance,      SK::DistanceTo,
    SK::Clearance,         SK::TouchdownSpeed, SK::Log,           SK::Param,
    SK::Latency,           SK::Loss,           SK::Separation,    SK::HorizontalSeparation,
    SK::VerticalSeparation};
const SK kBoolSignals[] = {SK::Landed, SK::Crashed, SK::Flying, SK::Inside, SK::Outside};

bool has_temporal(const dsl::Formula& f) {
  if (f.kind == Kind::Always || f.kind == Kind::Eventually || f.kind == Kind::Until ||
      f.kind == Kind::Dwell)
    return true;
  for (const auto& c : f.children)
    if (has_temporal(*c)) return true;
  return false;
}
}  // namespace

FormulaGenerator::FormulaGenerator(const Trace& trace, const ObservedVariables& observed,
                                   std::uint64_t seed, GeneratorOptions options)
    : options_(options),
      trace_(trace),
      observed_(observed),
      rng_(seed),
      drones_(static_cast<int>(trace.front().size())),
      last_tick_(static_cast<long>(trace.size()) - 1) {
  for (int d = 0; d < drones_; ++d) names_.push_back("cf" + std::to_string(d + 1));
}

dsl::Expectation FormulaGenerator::generate(int max_depth) {
  current_ = dsl::Expectation{};
  current_.name = "random";
  scope_.clear();
  polarity_ = +1;
  dsl::FormulaPtr f = formula(1 + pick(max_depth), true, absolute_to_end(0));
  // Mostly an explicit temporal operator at the top (the parser's implicit `always` is not
  // the monitor's business); a few bare formulas judged at tick 0 stay as they are.
  if (!has_temporal(*f) && chance(0.9)) f = always(f, absolute_to_end(0));
  current_.formula = f;
  current_.must_fail = chance(0.1);
  return current_;
}

dsl::SimTime FormulaGenerator::time_us() {
  const dsl::SimTime span_us = (last_tick_ + last_tick_ / 8 + 1) * kTickUs;
  switch (pick(8)) {
    case 0:
    case 1:
    case 2:  // on the ms grid
      return std::uniform_int_distribution<dsl::SimTime>(0, span_us / kTickUs)(rng_) * kTickUs;
    case 3:
    case 4:
    case 5:  // anywhere, floored by the semantics
      return std::uniform_int_distribution<dsl::SimTime>(0, span_us)(rng_);
    case 6:  // early: windows around the start
      return std::uniform_int_distribution<dsl::SimTime>(0, 20)(rng_) * kTickUs / (1 + pick(3));
    default:  // a third of the run, like `at 10 s / 3`
      return last_tick_ * kTickUs / 3;
  }
}

dsl::Window FormulaGenerator::window(bool allow_relative, bool allow_anchored) {
  const int kind = pick(allow_relative ? (allow_anchored ? 10 : 8) : 5);
  dsl::Window w;
  if (kind < 5) {  // absolute: during, from, by, at
    w.base = dsl::Window::Base::Absolute;
    dsl::SimTime a = time_us(), b = time_us();
    if (options_.avoid_absolute_windows_past_end) a = std::min(a, last_tick_ * kTickUs);
    if (a > b && chance(0.9)) std::swap(a, b);  // now and then an empty window
    switch (kind) {
      case 0:
      case 1:
        w.from = a;
        w.to = b;
        w.to_end = false;
        break;
      case 2:
        w.from = a;
        w.to_end = true;
        break;
      case 3:
        w.from = 0;
        w.to = b;
        w.to_end = false;
        break;
      default:
        w.from = a;
        w.to = a;
        w.to_end = false;
        break;
    }
    return w;
  }
  const dsl::SimTime length_us =
      std::uniform_int_distribution<dsl::SimTime>(0, (last_tick_ / 4 + 1) * kTickUs)(rng_);
  const dsl::SimTime from_us = chance(0.7) ? 0 : time_us() / 4;
  w.from = from_us;
  w.to = from_us + length_us;
  w.to_end = chance(0.15);
  w.base = kind < 8 ? dsl::Window::Base::Relative : dsl::Window::Base::Anchored;
  return w;
}

dsl::DroneTerm FormulaGenerator::drone_term() {
  if (!scope_.empty() && chance(0.8)) return var(scope_[pick(static_cast<int>(scope_.size()))]);
  return drone(pick(drones_));
}

dsl::DroneSet FormulaGenerator::drone_subset(bool allow_single) {
  dsl::DroneSet set;
  while (set.empty() || (!allow_single && set.size() < 2 && drones_ >= 2)) {
    set.clear();
    for (int d = 0; d < drones_; ++d)
      if (chance(0.6)) set.push_back(d);
  }
  return set;
}

double FormulaGenerator::threshold_near(const dsl::Signal& s) {
  // The value of the signal at a random tick, for a random drone of each variable.
  std::vector<int> assignment(current_.variables.size(), -1);
  for (std::size_t v = 0; v < assignment.size(); ++v) {
    const auto& set = current_.variables[v].set;
    assignment[v] = set[pick(static_cast<int>(set.size()))];
  }
  ReferenceEvaluator sampler(current_, trace_, names_, observed_);
  double x = 0;
  bool found = false;
  for (int attempt = 0; attempt < 8 && !found; ++attempt) {
    int a = -1, b = -1;
    x = sampler.signal_value(s, pick(static_cast<int>(trace_.size())), assignment, a, b);
    found = std::isfinite(x);
  }
  if (!found) x = chance(0.5) ? 0.0 : 1.0;
  switch (pick(4)) {
    case 0:
      return x;  // an exact tie with one sample
    case 1:
      return x + std::normal_distribution<double>(0, 1e-3)(rng_);
    case 2:
      return x + std::normal_distribution<double>(0, 0.1 + 0.2 * std::abs(x))(rng_);
    default:
      return x + std::uniform_real_distribution<double>(-1, 1)(rng_);
  }
}

dsl::FormulaPtr FormulaGenerator::atom(bool aggregate_allowed,
                                       const dsl::Window& aggregate_window) {
  if (chance(0.3)) {
    dsl::Signal s = signal(kBoolSignals[pick(5)], drone_term());
    if (s.kind == SK::Inside || s.kind == SK::Outside) {
      // A box around a position the fleet had, or with a face exactly on one.
      const auto& o = trace_[pick(static_cast<int>(trace_.size()))][pick(drones_)];
      const double half = std::uniform_real_distribution<double>(0.02, 1.0)(rng_);
      std::uniform_real_distribution<double> jitter(-half, half);
      const Eigen::Vector3d c =
          o.position_m + Eigen::Vector3d(jitter(rng_), jitter(rng_), jitter(rng_));
      s.box.min_m = {c.x() - half, c.y() - half, c.z() - half};
      s.box.max_m = {c.x() + half, c.y() + half, c.z() + half};
      if (chance(0.2)) s.box.max_m.z = o.position_m.z();
    }
    return boolean(s);
  }
  SK kind = kNumericSignals[pick(static_cast<int>(std::size(kNumericSignals)))];
  if ((kind == SK::Log || kind == SK::Param) && observed_.empty()) kind = SK::Altitude;
  dsl::Signal s = signal(kind, drone_term());
  if (kind == SK::Distance) s.other = drone_term();
  if (kind == SK::DistanceTo) {
    const auto& o = trace_[pick(static_cast<int>(trace_.size()))][pick(drones_)];
    s.point_m = {o.position_m.x(), o.position_m.y(), o.position_m.z() + (chance(0.5) ? 0.0 : 0.5)};
  }
  if (kind == SK::Log || kind == SK::Param) {
    // Only the variables of the given kind that the trace observes.
    std::vector<int> slots;
    for (std::size_t i = 0; i < observed_.size(); ++i)
      if (observed_[i].param == (kind == SK::Param)) slots.push_back(static_cast<int>(i));
    if (slots.empty()) {
      s.kind = kind = SK::Altitude;
    } else {
      s.name = observed_[slots[pick(static_cast<int>(slots.size()))]].name;
    }
  }
  if (kind == SK::Separation || kind == SK::HorizontalSeparation ||
      kind == SK::VerticalSeparation) {
    s.drone = {};
    s.set = drone_subset(chance(0.2));
    s.among_flying = chance(0.4);
  }
  const dsl::CompareOp op = static_cast<dsl::CompareOp>(pick(4));
  dsl::Aggregate aggregate = dsl::Aggregate::None;
  if (aggregate_allowed && chance(0.3)) aggregate = static_cast<dsl::Aggregate>(1 + pick(4));
  return compare(s, op, threshold_near(s), unit_of(kind), aggregate,
                 aggregate == dsl::Aggregate::None ? absolute_to_end(0) : aggregate_window);
}

dsl::FormulaPtr FormulaGenerator::anchor_event() {
  // An event: a true/false atom or a comparison, maybe negated; no temporal operator.
  dsl::FormulaPtr e = chance(0.6) ? boolean(signal(kBoolSignals[pick(3)], drone_term()))
                                  : atom(false, absolute_to_end(0));
  if (chance(0.2)) e = not_(e);
  if (chance(0.15)) e = and_(e, boolean(signal(SK::Flying, drone_term())));
  return e;
}

dsl::FormulaPtr FormulaGenerator::formula(int depth, bool aggregate_allowed,
                                          const dsl::Window& aggregate_window) {
  if (depth <= 0 || chance(0.2)) return atom(aggregate_allowed, aggregate_window);
  const dsl::Window none = absolute_to_end(0);
  switch (pick(11)) {
    case 0: {
      polarity_ = -polarity_;
      auto p = formula(depth - 1, false, none);
      polarity_ = -polarity_;
      return not_(p);
    }
    case 1:
      return and_(formula(depth - 1, false, none), formula(depth - 1, false, none));
    case 2:
      return or_(formula(depth - 1, false, none), formula(depth - 1, false, none));
    case 3: {
      polarity_ = -polarity_;  // the left side of implies counts one negation
      auto p = formula(depth - 1, false, none);
      polarity_ = -polarity_;
      return implies(p, formula(depth - 1, false, none));
    }
    case 4:
    case 5:
    case 6:
    case 7:
    case 8: {
      const int which = pick(4);
      const dsl::Window w = window(true, !options_.avoid_anchors_under_negation || polarity_ > 0);
      const bool absolute = w.base == dsl::Window::Base::Absolute;
      dsl::FormulaPtr anchor = w.base == dsl::Window::Base::Anchored ? anchor_event() : nullptr;
      // Aggregates only right under an operator with an absolute window, over that window.
      const auto child = [&] { return formula(depth - 1, absolute, w); };
      switch (which) {
        case 0:
          return always(child(), w, anchor);
        case 1:
          return eventually(child(), w, anchor);
        case 2: {
          auto p = child();
          return until(p, child(), w, anchor);
        }
        default: {
          const dsl::SimTime length_us =
              std::uniform_int_distribution<dsl::SimTime>(0, (last_tick_ / 5 + 1) * kTickUs)(rng_);
          return dwell(child(), chance(0.3) ? length_us / kTickUs * kTickUs : length_us, w, anchor);
        }
      }
    }
    default: {
      if (static_cast<int>(current_.variables.size()) >= kMaxVariables)
        return formula(depth - 1, aggregate_allowed, aggregate_window);
      const int v = static_cast<int>(current_.variables.size());
      dsl::DroneVariable variable;
      variable.set = drone_subset(true);
      variable.written = "x" + std::to_string(v);
      current_.variables.push_back(variable);
      const int n = static_cast<int>(variable.set.size());
      const auto q = static_cast<dsl::Quantifier>(pick(4));
      int count = 0;
      if (q == dsl::Quantifier::AtLeast) count = 1 + pick(n);
      if (q == dsl::Quantifier::AtMost) count = pick(n);
      scope_.push_back(v);
      if (q == dsl::Quantifier::AtMost) polarity_ = -polarity_;
      auto body = formula(depth - 1, aggregate_allowed, aggregate_window);
      if (q == dsl::Quantifier::AtMost) polarity_ = -polarity_;
      scope_.pop_back();
      return quantified(q, v, body, count);
    }
  }
}

}  // namespace crazysim::rt::stl_ref
