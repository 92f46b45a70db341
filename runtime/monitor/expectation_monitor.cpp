#include "runtime/monitor/expectation_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace crazysim::rt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const dsl::Predicate kNoPredicate;

// Signed distance from p to the surface of box b: positive inside (to the nearest face),
// negative outside (minus the distance to the box), 0 on the surface.
double signed_inside_m(const dsl::Box& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d lo(b.min_m.x, b.min_m.y, b.min_m.z);
  const Eigen::Vector3d hi(b.max_m.x, b.max_m.y, b.max_m.z);
  const Eigen::Vector3d below = lo - p, above = p - hi;
  const Eigen::Vector3d out = below.cwiseMax(above).cwiseMax(0.0);
  if (out.maxCoeff() > 0) return -out.norm();
  return std::min((p - lo).minCoeff(), (hi - p).minCoeff());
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
      return d.has_reference ? (d.position_m - d.reference_m).norm() : kNaN;
    default:
      return kNaN;
  }
}

// The robustness of a true/false signal: +1 / -1, or the signed distance for a box.
double bool_robustness(const dsl::Signal& s, const DroneObservation& d) {
  switch (s.kind) {
    case dsl::SignalKind::Landed:
      return d.landed ? 1 : -1;
    case dsl::SignalKind::Crashed:
      return d.crashed ? 1 : -1;
    case dsl::SignalKind::Flying:
      return d.flying ? 1 : -1;
    case dsl::SignalKind::Inside:
      return signed_inside_m(s.box, d.position_m);
    case dsl::SignalKind::Outside:
      return -signed_inside_m(s.box, d.position_m);
    default:
      return kNaN;
  }
}

bool mentions(const dsl::Predicate& p, dsl::SignalKind k) {
  if ((p.kind == dsl::Predicate::Kind::Compare || p.kind == dsl::Predicate::Kind::Bool) &&
      p.signal.kind == k)
    return true;
  for (const auto& c : p.children)
    if (c && mentions(*c, k)) return true;
  return false;
}

bool increasing(dsl::CompareOp op) {
  return op == dsl::CompareOp::Greater || op == dsl::CompareOp::GreaterEqual;
}

double robustness(dsl::CompareOp op, double value, double threshold) {
  return increasing(op) ? value - threshold : threshold - value;
}

bool strict(dsl::CompareOp op) {
  return op == dsl::CompareOp::Less || op == dsl::CompareOp::Greater;
}

}  // namespace

ExpectationMonitor::ExpectationMonitor(const dsl::Expectation& expectation, dsl::SimTime run_end,
                                       const std::vector<std::string>& drone_names)
    : exp_(expectation),
      plan_(expectation.predicate ? *expectation.predicate : kNoPredicate),
      names_(drone_names),
      from_(expectation.from),
      to_(expectation.to ? *expectation.to : run_end) {
  const auto& nodes = plan_.nodes();
  values_.resize(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const int d = nodes[n].domain;
    values_[n].resize(d >= 0 ? std::max(1, plan_.variables()[d].slots()) : 1);
  }
  accumulators_.resize(plan_.aggregates());
  for (const PlanNode& node : nodes) {
    if (node.accumulator < 0) continue;
    Accumulator& a = accumulators_[node.accumulator];
    const std::size_t n = values_[&node - nodes.data()].size();
    a.sum.assign(n, 0);
    a.sum_sq.assign(n, 0);
    a.max.assign(n, -kInf);
    a.min.assign(n, kInf);
    a.t_max_s.assign(n, 0);
    a.t_min_s.assign(n, 0);
    a.max_a.assign(n, -1);
    a.max_b.assign(n, -1);
    a.min_a.assign(n, -1);
    a.min_b.assign(n, -1);
    a.n.assign(n, 0);
  }
  const int root_domain = nodes.empty() ? -1 : nodes[0].out_domain;
  const std::size_t slots =
      root_domain >= 0 ? static_cast<std::size_t>(plan_.variables()[root_domain].slots()) : 1;
  Cell start;
  start.r = exp_.temporal == dsl::Temporal::Always ? kInf : -kInf;
  folded_.assign(slots, start);
  judged_.assign(slots, 0);
  // About 500 points per trace, on whole milliseconds.
  trace_every_ = std::max<dsl::SimTime>(1000, (to_ - from_) / 500 / 1000 * 1000);
  next_trace_ = from_;
}

// At a node of polarity p, "every" is min and "some" is max; a negative polarity swaps them.
bool ExpectationMonitor::reduces_by_min(int node) const {
  const PlanNode& n = plan_.nodes()[node];
  const bool every = plan_.variables()[n.domain].quantifier == dsl::Quantifier::Every;
  return (n.polarity > 0) == every;
}

ExpectationMonitor::Cell ExpectationMonitor::reduce(const std::vector<Cell>& cells,
                                                    bool take_min) const {
  Cell best;
  for (const Cell& c : cells) {
    if (std::isnan(c.r)) continue;
    if (std::isnan(best.r)) {
      best = c;
      continue;
    }
    // Ties: the one that fails at zero is worse for a min, better for a max.
    const bool better = take_min ? (c.r < best.r || (c.r == best.r && !c.zero_holds))
                                 : (c.r > best.r || (c.r == best.r && c.zero_holds));
    if (better) best = c;
  }
  return best;
}

bool ExpectationMonitor::holds(const Cell& c) { return c.r > 0 || (c.r == 0 && c.zero_holds); }

// separation(D): the pair the node's reduction would pick, without listing every pair when
// it is the closest one (the usual `separation(D) >= d`), else over all pairs.
void ExpectationMonitor::separation_leaf(int node, const std::vector<DroneObservation>& drones) {
  const PlanNode& n = plan_.nodes()[node];
  const dsl::Predicate& p = *n.p;
  const PlanVariable& var = plan_.variables()[n.var];
  std::vector<Cell>& out = values_[node];
  auto cell = [&](double distance_m, int a, int b) {
    Cell c;
    c.r = robustness(p.op, distance_m, p.threshold);
    c.a = a;
    c.b = b;
    c.zero_holds = !strict(p.op);
    return c;
  };
  if (!var.pairs.empty()) {
    for (std::size_t k = 0; k < var.pairs.size(); ++k) {
      auto [a, b] = var.pairs[k];
      out[k] = cell((drones[a].position_m - drones[b].position_m).norm(), a, b);
    }
    return;
  }
  // Reduced here: min of an increasing robustness is the closest pair, and so on.
  const bool closest = reduces_by_min(node) == increasing(p.op);
  if (closest) {
    points_.clear();
    for (int i : p.signal.drones) points_.push_back(drones[i].position_m);
    PointPair pair = closest_.find(points_);
    out[0] = pair.a >= 0 ? cell(pair.distance_m, p.signal.drones[pair.a], p.signal.drones[pair.b])
                         : Cell{};
    return;
  }
  double far = -1;
  int fa = -1, fb = -1;
  const auto& set = p.signal.drones;
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t j = i + 1; j < set.size(); ++j) {
      const double d = (drones[set[i]].position_m - drones[set[j]].position_m).norm();
      if (std::isfinite(d) && d > far) far = d, fa = set[i], fb = set[j];
    }
  out[0] = fa >= 0 ? cell(far, fa, fb) : Cell{};
}

void ExpectationMonitor::leaf(int node, const std::vector<DroneObservation>& drones, double now_s) {
  const PlanNode& n = plan_.nodes()[node];
  const dsl::Predicate& p = *n.p;
  std::vector<Cell>& out = values_[node];
  if (p.kind == dsl::Predicate::Kind::Bool) {
    // On the surface is inside, not outside (true/false signals are never 0).
    const bool zero_holds = p.signal.kind != dsl::SignalKind::Outside;
    for (std::size_t s = 0; s < out.size(); ++s) {
      const int i = p.signal.drones[s];
      Cell& c = out[s];
      c.r = bool_robustness(p.signal, drones[i]);
      c.a = i;
      c.zero_holds = zero_holds;
    }
    return;
  }
  if (p.signal.kind == dsl::SignalKind::Separation && p.aggregate == dsl::Aggregate::None) {
    separation_leaf(node, drones);
    return;
  }
  // One sample per slot: (value, drone, other drone).
  auto sample = [&](std::size_t s, double& v, int& a, int& b) {
    if (p.signal.kind == dsl::SignalKind::Separation) {  // an aggregate of the closest pair
      points_.clear();
      for (int i : p.signal.drones) points_.push_back(drones[i].position_m);
      PointPair pair = closest_.find(points_);
      v = pair.a >= 0 ? pair.distance_m : kNaN;
      a = pair.a >= 0 ? p.signal.drones[pair.a] : -1;
      b = pair.a >= 0 ? p.signal.drones[pair.b] : -1;
    } else if (p.signal.kind == dsl::SignalKind::Distance) {
      a = p.signal.drones.at(0);
      b = p.signal.others.at(0);
      v = (drones[a].position_m - drones[b].position_m).norm();
    } else {
      a = p.signal.drones.at(s);
      b = -1;
      v = drone_signal(p.signal.kind, drones[a]);
    }
  };
  for (std::size_t s = 0; s < out.size(); ++s) {
    double v = kNaN;
    int a = -1, b = -1;
    sample(s, v, a, b);
    Cell& c = out[s];
    c = Cell{};
    c.zero_holds = !strict(p.op);
    if (n.accumulator < 0) {
      if (std::isnan(v)) continue;
      c.r = robustness(p.op, v, p.threshold);
      c.a = a;
      c.b = b;
      continue;
    }
    Accumulator& acc = accumulators_[n.accumulator];
    if (!std::isnan(v)) {
      acc.sum[s] += v;
      acc.sum_sq[s] += v * v;
      acc.n[s] += 1;
      if (v > acc.max[s])
        acc.max[s] = v, acc.t_max_s[s] = now_s, acc.max_a[s] = a, acc.max_b[s] = b;
      if (v < acc.min[s])
        acc.min[s] = v, acc.t_min_s[s] = now_s, acc.min_a[s] = a, acc.min_b[s] = b;
    }
    if (acc.n[s] == 0) continue;
    const double count = static_cast<double>(acc.n[s]);
    double value = 0;
    switch (p.aggregate) {
      case dsl::Aggregate::Rms:
        value = std::sqrt(acc.sum_sq[s] / count);
        break;
      case dsl::Aggregate::Mean:
        value = acc.sum[s] / count;
        break;
      case dsl::Aggregate::Max:
      case dsl::Aggregate::None:
        value = acc.max[s];
        break;
    }
    c.r = robustness(p.op, value, p.threshold);
    // The worst sample: the largest for an upper bound, the smallest for a lower one
    // (swapped under a negation).
    const bool worst_is_max = (n.polarity > 0) != increasing(p.op);
    c.t_s = worst_is_max ? acc.t_max_s[s] : acc.t_min_s[s];
    c.a = worst_is_max ? acc.max_a[s] : acc.min_a[s];
    c.b = worst_is_max ? acc.max_b[s] : acc.min_b[s];
  }
}

void ExpectationMonitor::evaluate(int node, const std::vector<DroneObservation>& drones,
                                  double now_s) {
  using K = dsl::Predicate::Kind;
  const PlanNode& n = plan_.nodes()[node];
  std::vector<Cell>& out = values_[node];
  switch (n.p->kind) {
    case K::Compare:
    case K::Bool:
      leaf(node, drones, now_s);
      break;
    case K::Not: {
      evaluate(n.children[0], drones, now_s);
      for (std::size_t s = 0; s < out.size(); ++s) {
        out[s] = value_at(n.children[0], s);
        out[s].r = -out[s].r;
        out[s].zero_holds = !out[s].zero_holds;
      }
      break;
    }
    case K::And:
    case K::Or:
    case K::Implies: {
      evaluate(n.children[0], drones, now_s);
      evaluate(n.children[1], drones, now_s);
      const bool take_min = n.p->kind == K::And;
      for (std::size_t s = 0; s < out.size(); ++s) {
        Cell a = value_at(n.children[0], s);
        const Cell& b = value_at(n.children[1], s);
        if (n.p->kind == K::Implies) a.r = -a.r, a.zero_holds = !a.zero_holds;
        if (std::isnan(a.r)) {
          out[s] = b;
        } else if (std::isnan(b.r)) {
          out[s] = a;
        } else {
          const bool pick_a = take_min ? (a.r < b.r || (a.r == b.r && !a.zero_holds))
                                       : (a.r > b.r || (a.r == b.r && a.zero_holds));
          out[s] = pick_a ? a : b;
        }
      }
      break;
    }
  }
  // Reduced here: the one value is kept in the first cell.
  if (n.reduce && out.size() > 1) out[0] = reduce(out, reduces_by_min(node));
}

const ExpectationMonitor::Cell& ExpectationMonitor::value_at(int node, std::size_t slot) const {
  return plan_.nodes()[node].out_domain < 0 ? values_[node][0] : values_[node][slot];
}

void ExpectationMonitor::observe(dsl::SimTime t, const std::vector<DroneObservation>& drones) {
  if (t < from_ || t > to_ || !exp_.predicate || !plan_.problem().empty()) return;
  const double t_s = dsl::time_to_seconds(t);
  evaluate(0, drones, t_s);
  const PlanNode& root = plan_.nodes()[0];
  const std::vector<Cell>& cells = values_[0];
  const std::size_t slots = folded_.size();
  const Cell now =
      root.out_domain < 0
          ? cells[0]
          : reduce(cells, plan_.variables()[root.out_domain].quantifier == dsl::Quantifier::Every);
  if (t >= next_trace_ && std::isfinite(now.r)) {
    trace_.emplace_back(t_s, now.r);
    next_trace_ = t + trace_every_;
  }
  // Aggregates are judged once, on the whole window; other predicates at every instant.
  if (plan_.aggregates() > 0 && t + 1000 <= to_) return;
  if (std::isnan(now.r)) return;  // nothing to judge now
  if (!any_sample_) {
    held_at_first_ = holds(now);
    first_time_s_ = t_s;
  }
  any_sample_ = true;
  const bool always = exp_.temporal == dsl::Temporal::Always;
  for (std::size_t s = 0; s < slots; ++s) {
    const Cell& c = value_at(0, s);
    if (std::isnan(c.r)) continue;
    Cell& f = folded_[s];
    const bool worse = always ? (c.r < f.r || (c.r == f.r && !c.zero_holds && f.zero_holds))
                              : (c.r > f.r || (c.r == f.r && c.zero_holds && !f.zero_holds));
    if (!judged_[s] || worse) {
      f = c;
      if (std::isnan(f.t_s)) f.t_s = t_s;
    }
    judged_[s] = 1;
  }
}

ExpectationResult ExpectationMonitor::result() const {
  ExpectationResult r;
  r.name = exp_.name;
  r.line = exp_.where.line;
  r.text = exp_.text;
  r.seed_share = exp_.seed_share;
  r.must_fail = exp_.must_fail;
  r.margin_trace = trace_;
  if (!plan_.problem().empty()) {
    r.verdict = Verdict::Error;
    r.note = plan_.problem();
    return r;
  }
  const dsl::Predicate* p = exp_.predicate.get();
  r.unit = plan_.unit();
  if (!any_sample_) {
    // Never judged: its signals were undefined at every instant of the window (a
    // tracking_error with nothing to track). A promise nobody could check is not kept,
    // whichever its form, and `fails` does not turn that into an expected failure.
    r.verdict = Verdict::Fail;
    r.note = "never judged: its signals had no value in its window";
    if (p && mentions(*p, dsl::SignalKind::TrackingError))
      r.note += " (tracking_error needs a follow or a high-level command in flight)";
    return r;
  }
  // Each drone's own verdict, then for every (or some) drone of the set.
  const PlanNode& root = plan_.nodes()[0];
  const bool every = root.out_domain < 0 ||
                     plan_.variables()[root.out_domain].quantifier == dsl::Quantifier::Every;
  std::vector<Cell> judged;
  std::vector<std::string> unjudged;
  for (std::size_t s = 0; s < folded_.size(); ++s) {
    if (judged_[s]) {
      judged.push_back(folded_[s]);
    } else if (root.out_domain >= 0) {
      unjudged.push_back(names_.at(plan_.variables()[root.out_domain].set[s]));
    }
  }
  const Cell worst = reduce(judged, every);
  bool held = holds(worst);
  if (!unjudged.empty() && every) {
    // A drone whose promise could not be checked did not keep it.
    held = false;
    std::string list;
    for (const auto& n : unjudged) list += (list.empty() ? "" : ", ") + n;
    r.note = "never judged for " + list + ": its signals had no value in its window";
    r.worst_drones = unjudged;
  } else {
    if (!r.unit.empty() && std::isfinite(worst.r)) r.margin = worst.r;
    r.worst_time_s = worst.t_s;
    if (worst.a >= 0) r.worst_drones.push_back(names_.at(worst.a));
    if (worst.b >= 0) r.worst_drones.push_back(names_.at(worst.b));
  }
  // `eventually landed(cf1) by 12 s` holds at 0 s for a drone that starts on the floor:
  // say so, since nothing had to happen for it to pass.
  if (exp_.temporal == dsl::Temporal::Eventually && held && held_at_first_ &&
      plan_.aggregates() == 0)
    r.note =
        fmt::format("held already at the first instant of its window ({:.3f} s)", first_time_s_);
  if (exp_.must_fail)
    r.verdict = held ? Verdict::Fail : Verdict::XFail;
  else
    r.verdict = held ? Verdict::Pass : Verdict::Fail;
  return r;
}

}  // namespace crazysim::rt
