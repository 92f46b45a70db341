// The reference evaluator: each function below is one row of docs/verification.md ("What a verdict
// means").
#include "tests/runtime/monitor/stl_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crazysim::rt::stl_ref {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Kind = dsl::Formula::Kind;
using SK = dsl::SignalKind;

// floor(x / d) for integers of either sign (C++ division truncates towards zero).
long floor_div(dsl::SimTime x, dsl::SimTime d) {
  dsl::SimTime q = x / d;
  if ((x % d != 0) && ((x < 0) != (d < 0))) --q;
  return static_cast<long>(q);
}

RefValue make(double r, bool s, long tick, int a, int b) {
  RefValue v;
  v.r = r;
  v.zero_holds = s;
  v.tick = tick;
  v.a = a;
  v.b = b;
  return v;
}

// The value of an empty always / eventually: no drone, and no instant (-1) unless `tick`.
RefValue empty_default(bool for_always, long tick = -1) {
  RefValue v = for_always ? make(kInf, true, tick, -1, -1) : make(-kInf, false, tick, -1, -1);
  v.vacuous = true;
  return v;
}

// The signed distance of p to the box's surface: positive inside (to the nearest face),
// minus the euclidean distance to the box outside.
double signed_box_distance(const Eigen::Vector3d& p, const dsl::Box& box) {
  const double lo[3] = {box.min_m.x, box.min_m.y, box.min_m.z};
  const double hi[3] = {box.max_m.x, box.max_m.y, box.max_m.z};
  bool inside = true;
  double nearest_face = kInf;
  double outside_sq = 0;
  for (int i = 0; i < 3; ++i) {
    if (p[i] < lo[i]) {
      inside = false;
      outside_sq += (lo[i] - p[i]) * (lo[i] - p[i]);
    } else if (p[i] > hi[i]) {
      inside = false;
      outside_sq += (p[i] - hi[i]) * (p[i] - hi[i]);
    } else {
      nearest_face = std::min(nearest_face, std::min(p[i] - lo[i], hi[i] - p[i]));
    }
  }
  return inside ? nearest_face : -std::sqrt(outside_sq);
}

bool contains_bool_atom_other_than_box(const dsl::Formula& f, bool anchors) {
  if (f.kind == Kind::Bool && f.signal.kind != SK::Inside && f.signal.kind != SK::Outside)
    return true;
  for (const auto& c : f.children)
    if (contains_bool_atom_other_than_box(*c, anchors)) return true;
  return anchors && f.anchor && contains_bool_atom_other_than_box(*f.anchor, anchors);
}

// Every comparison's unit (inside/outside count as "m"), anchors included unless not.
void collect_units(const dsl::Formula& f, bool anchors, std::vector<std::string>& units) {
  if (f.kind == Kind::Compare) units.push_back(f.unit);
  if (f.kind == Kind::Bool && (f.signal.kind == SK::Inside || f.signal.kind == SK::Outside))
    units.push_back("m");
  for (const auto& c : f.children) collect_units(*c, anchors, units);
  if (f.anchor && anchors) collect_units(*f.anchor, anchors, units);
}

}  // namespace

bool holds(const RefValue& v) { return v.r > 0 || (v.r == 0 && v.zero_holds); }

bool value_less(const RefValue& x, const RefValue& y) {
  if (x.r != y.r) return x.r < y.r;
  return !x.zero_holds && y.zero_holds;
}

bool value_equal(const RefValue& x, const RefValue& y) {
  return x.r == y.r && x.zero_holds == y.zero_holds;
}

// Then, at the same place, what it came from: a signal's value before a missing value
// before an empty window's default.
int origin(const RefValue& v) { return v.vacuous ? 2 : v.no_value ? 1 : 0; }

bool provenance_less(const RefValue& x, const RefValue& y) {
  const int ox = origin(x), oy = origin(y);
  return std::tie(x.tick, x.a, x.b, ox) < std::tie(y.tick, y.a, y.b, oy);
}

RefValue min_value(const RefValue& x, const RefValue& y) {
  if (value_less(x, y)) return x;
  if (value_less(y, x)) return y;
  return provenance_less(y, x) ? y : x;
}

RefValue max_value(const RefValue& x, const RefValue& y) {
  if (value_less(y, x)) return x;
  if (value_less(x, y)) return y;
  return provenance_less(y, x) ? y : x;
}

RefValue negate(RefValue v) {
  v.r = -v.r;
  v.zero_holds = !v.zero_holds;
  return v;
}

std::string unit_of(dsl::SignalKind kind) {
  switch (kind) {
    case SK::Altitude:
    case SK::TrackingError:
    case SK::EstimatorError:
    case SK::Distance:
    case SK::DistanceTo:
    case SK::Clearance:
    case SK::Separation:
    case SK::HorizontalSeparation:
    case SK::VerticalSeparation:
    case SK::Inside:
    case SK::Outside:
      return "m";
    case SK::Speed:
    case SK::VerticalSpeed:
    case SK::HorizontalSpeed:
    case SK::TouchdownSpeed:
      return "m/s";
    case SK::Acceleration:
      return "m/s^2";
    case SK::Tilt:
    case SK::Yaw:
      return "rad";
    case SK::Battery:
      return "V";
    case SK::Latency:
      return "s";
    case SK::Log:
    case SK::Param:
    case SK::Loss:
    case SK::Landed:
    case SK::Crashed:
    case SK::Flying:
      return "";
  }
  return "";
}

ReferenceEvaluator::ReferenceEvaluator(const dsl::Expectation& expectation, const Trace& trace,
                                       const std::vector<std::string>& drone_names,
                                       const ObservedVariables& observed,
                                       ReferenceReadings readings)
    : readings_(readings),
      expectation_(expectation),
      trace_(trace),
      names_(drone_names),
      observed_(observed) {}

int ReferenceEvaluator::drone_of(const dsl::DroneTerm& term,
                                 const std::vector<int>& assignment) const {
  if (term.drone >= 0) return term.drone;
  if (term.variable >= 0 && term.variable < static_cast<int>(assignment.size()))
    return assignment[term.variable];
  return -1;
}

double ReferenceEvaluator::signal_value(const dsl::Signal& s, long k,
                                        const std::vector<int>& assignment, int& a, int& b) const {
  const double nan = DroneObservation::kNoValue;
  const std::vector<DroneObservation>& fleet = trace_[k];
  a = -1;
  b = -1;
  if (s.kind == SK::Separation || s.kind == SK::HorizontalSeparation ||
      s.kind == SK::VerticalSeparation) {
    // The smallest distance over the pairs (a < b) of the set, ties to the first pair.
    double best = kInf;
    std::vector<int> members;
    for (int d : s.set)
      if (!s.among_flying || fleet[d].flying) members.push_back(d);
    for (std::size_t i = 0; i < members.size(); ++i)
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        const Eigen::Vector3d delta = fleet[members[i]].position_m - fleet[members[j]].position_m;
        double dist = 0;
        if (s.kind == SK::Separation) dist = delta.norm();
        if (s.kind == SK::HorizontalSeparation) dist = delta.head<2>().norm();
        if (s.kind == SK::VerticalSeparation) dist = std::abs(delta.z());
        if (dist < best) {
          best = dist;
          a = members[i];
          b = members[j];
        }
      }
    return best;
  }
  const int d = drone_of(s.drone, assignment);
  a = d;
  const DroneObservation& o = fleet[d];
  switch (s.kind) {
    case SK::Altitude:
      return o.position_m.z();
    case SK::Speed:
      return o.velocity_mps.norm();
    case SK::VerticalSpeed:
      return o.velocity_mps.z();
    case SK::HorizontalSpeed:
      return o.velocity_mps.head<2>().norm();
    case SK::Acceleration:
      return o.acceleration_mps2.norm();  // NaN at the first sample
    case SK::Tilt:
      return o.tilt_rad;
    case SK::Yaw:
      return o.yaw_rad;
    case SK::TrackingError:
      return o.has_reference ? (o.position_m - o.reference_m).norm() : nan;
    case SK::EstimatorError:
      return (o.estimate_m - o.position_m).norm();
    case SK::Battery:
      return o.battery_v;
    case SK::Distance: {
      const int other = drone_of(s.other, assignment);
      b = other;
      return (o.position_m - fleet[other].position_m).norm();
    }
    case SK::DistanceTo:
      return (o.position_m - Eigen::Vector3d(s.point_m.x, s.point_m.y, s.point_m.z)).norm();
    case SK::Clearance:
      return o.clearance_m;
    case SK::TouchdownSpeed:
      return o.touchdown_speed_mps;
    case SK::Log:
    case SK::Param: {
      const ObservedVariable wanted{s.name, s.kind == SK::Param};
      for (std::size_t slot = 0; slot < observed_.size(); ++slot)
        if (observed_[slot] == wanted) return slot < o.values.size() ? o.values[slot] : nan;
      return nan;
    }
    case SK::Latency:
      return o.uplink_latency_s;
    case SK::Loss:
      return o.uplink_loss;
    case SK::Landed:
      return o.landed ? 1 : -1;
    case SK::Crashed:
      return o.crashed ? 1 : -1;
    case SK::Flying:
      return o.flying ? 1 : -1;
    case SK::Inside:
    case SK::Outside:
      return signed_box_distance(o.position_m, s.box);
    default:
      return nan;
  }
}

// The robustness of `x op c`, attained at (tick, a, b).
static RefValue compare_value(double x, dsl::CompareOp op, double c, long tick, int a, int b) {
  switch (op) {
    case dsl::CompareOp::LessEqual:
      return make(c - x, true, tick, a, b);
    case dsl::CompareOp::Less:
      return make(c - x, false, tick, a, b);
    case dsl::CompareOp::GreaterEqual:
      return make(x - c, true, tick, a, b);
    case dsl::CompareOp::Greater:
      return make(x - c, false, tick, a, b);
  }
  return make(0, true, tick, a, b);
}

// No value: the worst for the verdict, by polarity.
static RefValue no_value_at(int polarity, long tick, int a, int b) {
  RefValue v = polarity > 0 ? make(-kInf, false, tick, a, b) : make(kInf, true, tick, a, b);
  v.no_value = true;
  return v;
}

RefValue ReferenceEvaluator::atom(const dsl::Formula& f, long k, const std::vector<int>& assignment,
                                  int polarity) {
  int a = -1, b = -1;
  const double x = signal_value(f.signal, k, assignment, a, b);
  if (std::isnan(x)) return no_value_at(polarity, k, a, b);
  if (f.kind == Kind::Bool) {
    if (f.signal.kind == SK::Inside) return make(x, true, k, a, b);
    if (f.signal.kind == SK::Outside) return make(-x, false, k, a, b);
    return make(x, true, k, a, b);  // +-1
  }
  return compare_value(x, f.op, f.threshold, k, a, b);
}

RefValue ReferenceEvaluator::aggregate_atom(const dsl::Formula& f, long k,
                                            const std::vector<int>& assignment, int polarity) {
  const auto [lo, hi] = window_ticks(f, k, assignment, polarity);
  double sum = 0, sum_sq = 0;
  long samples = 0;
  double largest = -kInf, smallest = kInf;
  long largest_tick = -1, smallest_tick = -1;
  int largest_a = -1, largest_b = -1, smallest_a = -1, smallest_b = -1;
  for (long j = lo; j <= hi; ++j) {
    int a = -1, b = -1;
    const double x = signal_value(f.signal, j, assignment, a, b);
    if (std::isnan(x)) continue;
    ++samples;
    sum += x;  // in tick order
    sum_sq += x * x;
    if (largest_tick < 0 || x > largest) {
      largest = x;
      largest_tick = j;
      largest_a = a;
      largest_b = b;
    }
    if (smallest_tick < 0 || x < smallest) {
      smallest = x;
      smallest_tick = j;
      smallest_a = a;
      smallest_b = b;
    }
  }
  if (samples == 0) {
    // No sample with a value: the no-value rule, at the tick judged (the atom's own row).
    int a = -1, b = -1;
    signal_value(f.signal, std::clamp(k, 0L, last_tick()), assignment, a, b);
    return no_value_at(polarity, readings_.empty_aggregate_at_window_start ? lo : k, a, b);
  }
  const bool upper_bound = f.op == dsl::CompareOp::Less || f.op == dsl::CompareOp::LessEqual;
  double value = 0;
  bool at_largest = upper_bound;
  switch (f.aggregate) {
    case dsl::Aggregate::Max:
      value = largest;
      at_largest = true;
      break;
    case dsl::Aggregate::Min:
      value = smallest;
      at_largest = false;
      break;
    case dsl::Aggregate::Mean:
      value = sum / static_cast<double>(samples);
      break;
    case dsl::Aggregate::Rms:
      value = std::sqrt(sum_sq / static_cast<double>(samples));
      break;
    case dsl::Aggregate::None:
      break;
  }
  return at_largest
             ? compare_value(value, f.op, f.threshold, largest_tick, largest_a, largest_b)
             : compare_value(value, f.op, f.threshold, smallest_tick, smallest_a, smallest_b);
}

std::pair<long, long> ReferenceEvaluator::window_ticks(const dsl::Formula& f, long k,
                                                       const std::vector<int>& assignment,
                                                       int polarity) {
  const long n = last_tick();
  const dsl::Window& w = f.window;
  dsl::SimTime base_us = 0;  // absolute
  if (w.base == dsl::Window::Base::Relative) base_us = static_cast<dsl::SimTime>(k) * kTickUs;
  if (w.base == dsl::Window::Base::Anchored) {
    // e: the first tick at which the event holds; none: the window is empty.
    long e = -1;
    for (long j = 0; j <= n && e < 0; ++j)
      if (holds(rho(*f.anchor, j, assignment, readings_.anchor_judged_on_its_own ? +1 : polarity)))
        e = j;
    if (e < 0) return {1, 0};
    base_us = static_cast<dsl::SimTime>(e) * kTickUs;
  }
  const long lo = floor_div(base_us + w.from, kTickUs);
  const long hi = w.to_end ? n : std::min(floor_div(base_us + w.to, kTickUs), n);
  return {std::max(lo, 0L), hi};
}

RefValue ReferenceEvaluator::rho(const dsl::Formula& f, long k, const std::vector<int>& assignment,
                                 int polarity) {
  // An always / eventually / dwell over an absolute or anchored window has, by its
  // definition, the same value at every tick: it is cached once (at the tick first asked).
  const bool same_at_every_tick =
      (f.kind == Kind::Always || f.kind == Kind::Eventually || f.kind == Kind::Dwell) &&
      f.window.base != dsl::Window::Base::Relative && !readings_.empty_window_at_judged_tick;
  auto& slots = cache_[Key{&f, assignment, polarity}];
  if (slots.empty()) slots.resize(trace_.size());
  const long slot = same_at_every_tick ? 0 : k;
  if (!slots[slot]) slots[slot] = rho_uncached(f, k, assignment, polarity);
  return *slots[slot];
}

RefValue ReferenceEvaluator::rho_uncached(const dsl::Formula& f, long k,
                                          const std::vector<int>& assignment, int polarity) {
  const auto child = [&](int i, long at, int pol) {
    return rho(*f.children[i], at, assignment, pol);
  };
  const long empty_tick = readings_.empty_window_at_judged_tick ? k : -1;
  switch (f.kind) {
    case Kind::Compare:
      return f.aggregate == dsl::Aggregate::None ? atom(f, k, assignment, polarity)
                                                 : aggregate_atom(f, k, assignment, polarity);
    case Kind::Bool:
      return atom(f, k, assignment, polarity);
    case Kind::Not:
      return negate(child(0, k, -polarity));
    case Kind::And:
      return min_value(child(0, k, polarity), child(1, k, polarity));
    case Kind::Or:
      return max_value(child(0, k, polarity), child(1, k, polarity));
    case Kind::Implies:
      return max_value(negate(child(0, k, -polarity)), child(1, k, polarity));
    case Kind::Always: {
      const auto [lo, hi] = window_ticks(f, k, assignment, polarity);
      RefValue v = empty_default(true, empty_tick);
      for (long j = lo; j <= hi; ++j)
        v = j == lo ? child(0, j, polarity) : min_value(v, child(0, j, polarity));
      return v;
    }
    case Kind::Eventually: {
      const auto [lo, hi] = window_ticks(f, k, assignment, polarity);
      RefValue v = empty_default(false, empty_tick);
      for (long j = lo; j <= hi; ++j)
        v = j == lo ? child(0, j, polarity) : max_value(v, child(0, j, polarity));
      return v;
    }
    case Kind::Until: {
      // max over j in W(k) of min(Q at j, min of P over k..j); k..j is empty when j < k.
      const auto [lo, hi] = window_ticks(f, k, assignment, polarity);
      RefValue best = empty_default(false, empty_tick);
      // min of P over k..j, grown with j (none yet while j < k).
      std::optional<RefValue> p_since_k;
      for (long i = k; i < lo && lo <= hi; ++i)
        p_since_k =
            p_since_k ? min_value(*p_since_k, child(0, i, polarity)) : child(0, i, polarity);
      for (long j = lo; j <= hi; ++j) {
        if (j >= k)
          p_since_k =
              p_since_k ? min_value(*p_since_k, child(0, j, polarity)) : child(0, j, polarity);
        RefValue v = child(1, j, polarity);
        if (j >= k) v = min_value(v, *p_since_k);
        best = j == lo ? v : max_value(best, v);
      }
      return best;
    }
    case Kind::Dwell: {
      const auto [lo, hi] = window_ticks(f, k, assignment, polarity);
      const long n = static_cast<long>((f.dwell + kTickUs - 1) / kTickUs);  // ceil(L / 1 ms)
      RefValue best = empty_default(false, empty_tick);
      bool first = true;
      for (long j = lo; j + n <= hi; ++j) {
        RefValue v = child(0, j, polarity);
        for (long i = j + 1; i <= j + n; ++i) v = min_value(v, child(0, i, polarity));
        best = first ? v : max_value(best, v);
        first = false;
      }
      return best;
    }
    case Kind::Quantified: {
      const dsl::DroneSet& set = expectation_.variables[f.variable].set;
      const int body_polarity = f.quantifier == dsl::Quantifier::AtMost ? -polarity : polarity;
      std::vector<RefValue> values;
      std::vector<int> bound = assignment;
      if (static_cast<int>(bound.size()) < static_cast<int>(expectation_.variables.size()))
        bound.resize(expectation_.variables.size(), -1);
      for (int d : set) {
        bound[f.variable] = d;
        values.push_back(rho(*f.children[0], k, bound, body_polarity));
      }
      if (f.quantifier == dsl::Quantifier::All || f.quantifier == dsl::Quantifier::Some) {
        RefValue v = values[0];
        for (std::size_t i = 1; i < values.size(); ++i)
          v = f.quantifier == dsl::Quantifier::All ? min_value(v, values[i])
                                                   : max_value(v, values[i]);
        return v;
      }
      // The K-th largest, attained where the first (smallest provenance) equal one was.
      const int kth = f.quantifier == dsl::Quantifier::AtLeast ? f.count : f.count + 1;
      RefValue v;
      if (kth <= 0) {
        v = make(kInf, true, -1, -1, -1);
      } else if (kth > static_cast<int>(values.size())) {
        v = make(-kInf, false, -1, -1, -1);
      } else {
        std::vector<RefValue> sorted = values;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [](const RefValue& x, const RefValue& y) { return value_less(y, x); });
        const RefValue target = sorted[kth - 1];
        bool found = false;
        for (const RefValue& candidate : values)
          if (value_equal(candidate, target) && (!found || provenance_less(candidate, v))) {
            v = candidate;
            found = true;
          }
      }
      return f.quantifier == dsl::Quantifier::AtLeast ? v : negate(v);
    }
  }
  return make(0, true, k, -1, -1);
}

RefResult ReferenceEvaluator::evaluate() {
  RefResult out;
  const std::vector<int> none(expectation_.variables.size(), -1);
  const RefValue v = rho(*expectation_.formula, 0, none, +1);
  out.robustness = v.r;
  out.zero_holds = v.zero_holds;
  out.holds = holds(v);
  out.no_value = v.no_value;
  out.passes = expectation_.must_fail
                   ? !out.holds && !(readings_.xfail_needs_a_value && out.no_value)
                   : out.holds;
  out.vacuous = v.vacuous;
  if (v.tick >= 0 && !v.vacuous) out.worst_time_s = static_cast<double>(v.tick) * 1e-3;
  if (v.a >= 0) out.worst_drones.push_back(names_[v.a]);
  if (v.b >= 0) out.worst_drones.push_back(names_[v.b]);
  const bool anchors = !readings_.margin_without_anchors;
  std::vector<std::string> units;
  collect_units(*expectation_.formula, anchors, units);
  const bool one_unit =
      !units.empty() && std::all_of(units.begin(), units.end(),
                                    [&](const std::string& u) { return u == units.front(); });
  if (one_unit && !contains_bool_atom_other_than_box(*expectation_.formula, anchors) &&
      std::isfinite(v.r))
    out.margin = v.r;
  return out;
}

}  // namespace crazysim::rt::stl_ref
