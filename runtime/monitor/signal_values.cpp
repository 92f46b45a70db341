#include "runtime/monitor/signal_values.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt {

double signed_inside_m(const dsl::Box& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d lo(b.min_m.x, b.min_m.y, b.min_m.z);
  const Eigen::Vector3d hi(b.max_m.x, b.max_m.y, b.max_m.z);
  const Eigen::Vector3d below = lo - p, above = p - hi;
  const Eigen::Vector3d out = below.cwiseMax(above).cwiseMax(0.0);
  if (out.maxCoeff() > 0) return -out.norm();
  return std::min((p - lo).minCoeff(), (hi - p).minCoeff());
}

SignalSample drone_signal(const dsl::Signal& s, const std::vector<DroneObservation>& drones,
                          int drone, int other, int slot) {
  using K = dsl::SignalKind;
  const DroneObservation& d = drones[drone];
  SignalSample out;
  out.a = drone;
  switch (s.kind) {
    case K::Altitude:
      out.value = d.position_m.z();
      break;
    case K::Speed:
      out.value = d.velocity_mps.norm();
      break;
    case K::VerticalSpeed:
      out.value = d.velocity_mps.z();
      break;
    case K::HorizontalSpeed:
      out.value = d.velocity_mps.head<2>().norm();
      break;
    case K::Acceleration:
      out.value = d.acceleration_mps2.norm();
      break;
    case K::Tilt:
      out.value = d.tilt_rad;
      break;
    case K::Yaw:
      out.value = d.yaw_rad;
      break;
    case K::TrackingError:
      out.value =
          d.has_reference ? (d.position_m - d.reference_m).norm() : DroneObservation::kNoValue;
      break;
    case K::EstimatorError:
      out.value = (d.estimate_m - d.position_m).norm();
      break;
    case K::Battery:
      out.value = d.battery_v;
      break;
    case K::Distance:
      out.value = (d.position_m - drones[other].position_m).norm();
      out.b = other;
      break;
    case K::DistanceTo:
      out.value = (d.position_m - Eigen::Vector3d(s.point_m.x, s.point_m.y, s.point_m.z)).norm();
      break;
    case K::Clearance:
      out.value = d.clearance_m;
      break;
    case K::TouchdownSpeed:
      out.value = d.touchdown_speed_mps;
      break;
    case K::Log:
    case K::Param:
      out.value = slot >= 0 && slot < static_cast<int>(d.values.size())
                      ? d.values[static_cast<std::size_t>(slot)]
                      : DroneObservation::kNoValue;
      break;
    case K::Latency:
      out.value = d.uplink_latency_s;
      break;
    case K::Loss:
      out.value = d.uplink_loss;
      break;
    default:
      break;
  }
  return out;
}

double bool_signal(const dsl::Signal& s, const DroneObservation& d) {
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
      return DroneObservation::kNoValue;
  }
}

SignalSample SetSignal::sample(const dsl::Signal& s, const std::vector<DroneObservation>& drones) {
  members_.clear();
  for (int i : s.set)
    if (!s.among_flying || drones[i].flying) members_.push_back(i);
  SignalSample out;
  out.value = std::numeric_limits<double>::infinity();
  if (members_.size() < 2) return out;
  if (s.kind == dsl::SignalKind::VerticalSeparation) {
    // Sorted by height, the closest pair in z is a neighbouring one; ties to the smallest pair.
    heights_.clear();
    for (int i : members_) heights_.emplace_back(drones[i].position_m.z(), i);
    std::sort(heights_.begin(), heights_.end());
    for (std::size_t k = 1; k < heights_.size(); ++k) {
      const double dz = std::abs(heights_[k].first - heights_[k - 1].first);
      const int a = std::min(heights_[k].second, heights_[k - 1].second);
      const int b = std::max(heights_[k].second, heights_[k - 1].second);
      if (dz < out.value || (dz == out.value && (a < out.a || (a == out.a && b < out.b)))) {
        out.value = dz;
        out.a = a;
        out.b = b;
      }
    }
    // Equal heights beyond a neighbour: every pair at the same height has dz = 0; the
    // smallest such pair is among the run of equal heights, so look through it.
    if (out.value == 0) {
      for (std::size_t k = 0; k < heights_.size(); ++k)
        for (std::size_t j = k + 1; j < heights_.size() && heights_[j].first == heights_[k].first;
             ++j) {
          const int a = std::min(heights_[k].second, heights_[j].second);
          const int b = std::max(heights_[k].second, heights_[j].second);
          if (a < out.a || (a == out.a && b < out.b)) out.a = a, out.b = b;
        }
    }
    return out;
  }
  points_.clear();
  const bool flat = s.kind == dsl::SignalKind::HorizontalSeparation;
  for (int i : members_) {
    Eigen::Vector3d p = drones[i].position_m;
    if (flat) p.z() = 0;
    points_.push_back(p);
  }
  const PointPair pair = closest_.find(points_);
  if (pair.a < 0) return out;
  out.value = pair.distance_m;
  out.a = members_[static_cast<std::size_t>(pair.a)];
  out.b = members_[static_cast<std::size_t>(pair.b)];
  return out;
}

}  // namespace crazysim::rt
