#include "runtime/monitor/expectation_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace crazysim::rt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool inside(const dsl::Box& b, const Eigen::Vector3d& p) {
  return p.x() >= b.min_m.x && p.x() <= b.max_m.x && p.y() >= b.min_m.y && p.y() <= b.max_m.y &&
         p.z() >= b.min_m.z && p.z() <= b.max_m.z;
}

bool bool_signal(const dsl::Signal& s, const DroneObservation& d) {
  switch (s.kind) {
    case dsl::SignalKind::Landed:
      return d.landed;
    case dsl::SignalKind::Crashed:
      return d.crashed;
    case dsl::SignalKind::Flying:
      return d.flying;
    case dsl::SignalKind::Inside:
      return inside(s.box, d.position_m);
    default:
      return false;
  }
}

// A per-drone numeric signal; NaN when it has no value now (no reference to track).
double drone_signal(dsl::SignalKind k, const DroneObservation& d) {
  switch (k) {
    case dsl::SignalKind::Altitude:
      return d.position_m.z();
    case dsl::SignalKind::Speed:
      return d.velocity_mps.norm();
    case dsl::SignalKind::Tilt:
      return d.tilt_rad;
    case dsl::SignalKind::Battery:
      return d.battery_v;
    case dsl::SignalKind::TrackingError:
      return d.has_reference ? (d.position_m - d.reference_m).norm() : std::nan("");
    default:
      return std::nan("");
  }
}

bool mentions(const dsl::Predicate& p, dsl::SignalKind k) {
  if (p.kind == dsl::Predicate::Kind::Compare && p.signal.kind == k) return true;
  for (const auto& c : p.children)
    if (c && mentions(*c, k)) return true;
  return false;
}

bool fleet_signal(dsl::SignalKind k) {
  return k == dsl::SignalKind::Separation || k == dsl::SignalKind::Distance;
}

double robustness(dsl::CompareOp op, double value, double threshold) {
  switch (op) {
    case dsl::CompareOp::Less:
    case dsl::CompareOp::LessEqual:
      return threshold - value;
    case dsl::CompareOp::Greater:
    case dsl::CompareOp::GreaterEqual:
      return value - threshold;
  }
  return 0;
}

bool holds(dsl::CompareOp op, double r) {
  return (op == dsl::CompareOp::Less || op == dsl::CompareOp::Greater) ? r > 0 : r >= 0;
}

}  // namespace

ExpectationMonitor::ExpectationMonitor(const dsl::Expectation& expectation, dsl::SimTime run_end,
                                       const std::vector<std::string>& drone_names)
    : exp_(expectation),
      names_(drone_names),
      from_(expectation.from),
      to_(expectation.to ? *expectation.to : run_end) {
  folded_ = exp_.temporal == dsl::Temporal::Always ? kInf : -kInf;
  if (exp_.predicate) collect_accumulators(*exp_.predicate);
  // About 500 points per trace, on whole milliseconds.
  trace_every_ = std::max<dsl::SimTime>(1000, (to_ - from_) / 500 / 1000 * 1000);
  next_trace_ = from_;
}

void ExpectationMonitor::collect_accumulators(const dsl::Predicate& p) {
  if (p.kind == dsl::Predicate::Kind::Compare && p.aggregate != dsl::Aggregate::None) {
    has_aggregate_ = true;
    Accumulator a;
    std::size_t n = fleet_signal(p.signal.kind) ? 1 : p.signal.drones.size();
    a.sum.assign(n, 0);
    a.sum_sq.assign(n, 0);
    a.max.assign(n, -kInf);
    a.n.assign(n, 0);
    accumulators_.push_back(std::move(a));
  }
  for (const auto& c : p.children) collect_accumulators(*c);
}

ExpectationMonitor::Value ExpectationMonitor::evaluate(const dsl::Predicate& p,
                                                       const std::vector<DroneObservation>& drones,
                                                       int& acc_index, bool accumulate) {
  using K = dsl::Predicate::Kind;
  Value out;
  switch (p.kind) {
    case K::Bool: {
      for (int i : p.signal.drones) {
        double r = bool_signal(p.signal, drones[i]) ? 1.0 : -1.0;
        if (r < out.r) out.r = r, out.a = i, out.b = -1;
      }
      return out;
    }
    case K::Compare: {
      Accumulator* acc = nullptr;
      if (p.aggregate != dsl::Aggregate::None) acc = &accumulators_[acc_index++];
      auto judge = [&](std::size_t slot, double v, int a, int b) {
        if (std::isnan(v)) return;
        if (acc) {
          if (accumulate) {
            acc->sum[slot] += v;
            acc->sum_sq[slot] += v * v;
            acc->max[slot] = std::max(acc->max[slot], v);
            acc->n[slot] += 1;
          }
          if (acc->n[slot] == 0) return;
          double n = static_cast<double>(acc->n[slot]);
          switch (p.aggregate) {
            case dsl::Aggregate::Rms:
              v = std::sqrt(acc->sum_sq[slot] / n);
              break;
            case dsl::Aggregate::Mean:
              v = acc->sum[slot] / n;
              break;
            case dsl::Aggregate::Max:
              v = acc->max[slot];
              break;
            case dsl::Aggregate::None:
              break;
          }
        }
        double r = robustness(p.op, v, p.threshold);
        if (r < out.r) out.r = r, out.a = a, out.b = b;
      };
      if (p.signal.kind == dsl::SignalKind::Separation) {
        points_.clear();
        for (int i : p.signal.drones) points_.push_back(drones[i].position_m);
        PointPair pair = closest_.find(points_);
        if (pair.a >= 0)
          judge(0, pair.distance_m, p.signal.drones[pair.a], p.signal.drones[pair.b]);
      } else if (p.signal.kind == dsl::SignalKind::Distance) {
        if (!p.signal.drones.empty() && !p.signal.others.empty()) {
          int a = p.signal.drones[0], b = p.signal.others[0];
          judge(0, (drones[a].position_m - drones[b].position_m).norm(), a, b);
        }
      } else {
        for (std::size_t s = 0; s < p.signal.drones.size(); ++s) {
          int i = p.signal.drones[s];
          judge(s, drone_signal(p.signal.kind, drones[i]), i, -1);
        }
      }
      return out;
    }
    case K::Not: {
      Value v = evaluate(*p.children.at(0), drones, acc_index, accumulate);
      v.r = -v.r;
      return v;
    }
    case K::And:
    case K::Or:
    case K::Implies: {
      Value a = evaluate(*p.children.at(0), drones, acc_index, accumulate);
      Value b = evaluate(*p.children.at(1), drones, acc_index, accumulate);
      if (p.kind == K::Implies) a.r = -a.r;
      bool take_a = p.kind == K::And ? a.r <= b.r : a.r >= b.r;
      return take_a ? a : b;
    }
  }
  return out;
}

void ExpectationMonitor::observe(dsl::SimTime t, const std::vector<DroneObservation>& drones) {
  if (t < from_ || t > to_ || !exp_.predicate) return;
  int acc_index = 0;
  Value v = evaluate(*exp_.predicate, drones, acc_index, true);
  const double t_s = dsl::time_to_seconds(t);
  if (t >= next_trace_ && std::isfinite(v.r)) {
    trace_.emplace_back(t_s, v.r);
    next_trace_ = t + trace_every_;
  }
  // Aggregates are judged once, on the whole window; other predicates at every instant.
  if (has_aggregate_ && t + 1000 <= to_) return;
  if (std::isinf(v.r) && v.r > 0) return;  // vacuous: nothing to judge now
  if (!any_sample_) {
    const dsl::Predicate& p = *exp_.predicate;
    held_at_first_ = p.kind == dsl::Predicate::Kind::Compare ? holds(p.op, v.r) : v.r > 0;
    first_time_s_ = t_s;
  }
  any_sample_ = true;
  bool better_worst = exp_.temporal == dsl::Temporal::Always ? v.r < folded_ : v.r > folded_;
  if (better_worst) {
    folded_ = v.r;
    folded_time_s_ = t_s;
    folded_drones_.clear();
    if (v.a >= 0) folded_drones_.push_back(v.a);
    if (v.b >= 0) folded_drones_.push_back(v.b);
  }
}

ExpectationResult ExpectationMonitor::result() const {
  ExpectationResult r;
  r.name = exp_.name;
  r.line = exp_.where.line;
  r.text = exp_.text;
  r.seed_share = exp_.seed_share;
  r.must_fail = exp_.must_fail;
  const dsl::Predicate* p = exp_.predicate.get();
  const bool single = p && p->kind == dsl::Predicate::Kind::Compare;
  if (single) r.unit = p->unit;
  bool held;
  if (!any_sample_) {
    // Never judged: its signals were undefined at every instant of the window (a
    // tracking_error with nothing to track). A promise nobody could check is not kept,
    // whichever its form, and `fails` does not turn that into an expected failure.
    r.verdict = Verdict::Fail;
    r.note = "never judged: its signals had no value in its window";
    if (mentions(*p, dsl::SignalKind::TrackingError))
      r.note += " (tracking_error needs a follow or a high-level command in flight)";
    r.margin_trace = trace_;
    return r;
  } else {
    held = single ? holds(p->op, folded_) : folded_ > 0;
    if (single && std::isfinite(folded_)) r.margin = folded_;
    r.worst_time_s = folded_time_s_;
    for (int i : folded_drones_) r.worst_drones.push_back(names_.at(i));
  }
  // `eventually landed(cf1) by 12 s` holds at 0 s for a drone that starts on the floor:
  // say so, since nothing had to happen for it to pass.
  if (exp_.temporal == dsl::Temporal::Eventually && held && held_at_first_ && !has_aggregate_)
    r.note =
        fmt::format("held already at the first instant of its window ({:.3f} s)", first_time_s_);
  if (exp_.must_fail)
    r.verdict = held ? Verdict::Fail : Verdict::XFail;
  else
    r.verdict = held ? Verdict::Pass : Verdict::Fail;
  r.margin_trace = trace_;
  return r;
}

}  // namespace crazysim::rt
