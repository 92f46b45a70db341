#include "runtime/sensors/multiranger.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crazysim::rt {

Multiranger::Multiranger(bool noise, std::uint64_t seed, int drone, const MultirangerConfig& config)
    : noise_(noise), config_(config), rng_(seed, drone, Stream::Ranger) {}

double Multiranger::range_in_view(const DroneTruth& truth, const Eigen::Vector3d& axis_body,
                                  const Geometry& geometry, double half_fov_rad) {
  // Two unit vectors across the axis, then the axis and eight rays around the cone's edge.
  const Eigen::Vector3d u = axis_body.unitOrthogonal(), v = axis_body.cross(u);
  const double c = std::cos(half_fov_rad), s = std::sin(half_fov_rad);
  // The axis sees the floor (a tilted drone's front sensor does); the edge rays do not, or a
  // level drone's horizontal sensors would read the floor 4.3 heights away.
  double best = geometry.ray_cast_m(truth.position_m, truth.attitude * axis_body);
  for (int k = 0; k < 8; ++k) {
    const double a = k * 0.785398163397448;  // 45 deg apart
    const Eigen::Vector3d ray = c * axis_body + s * (std::cos(a) * u + std::sin(a) * v);
    best = std::min(best, geometry.ray_cast_m(truth.position_m, truth.attitude * ray, false));
  }
  return best;
}

void Multiranger::sample(std::uint64_t tick, const DroneTruth& truth, const Geometry& geometry,
                         fw::SensorInput& out) {
  out.ranges_fresh = tick % static_cast<std::uint64_t>(config_.period_ticks) == 0;
  if (!out.ranges_fresh) return;
  static const Eigen::Vector3d kAxes[5] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                           Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 5; ++i) {
    const double range = range_in_view(truth, kAxes[i], geometry, config_.half_fov_rad);
    if (!(range <= config_.max_range_m)) {
      out.ranges_m[i] = std::numeric_limits<float>::infinity();
      continue;
    }
    double r = range;
    if (noise_) r += (config_.noise_m + config_.noise_per_m * range) * rng_.normal();
    out.ranges_m[i] = static_cast<float>(std::max(0.0, r));
  }
}

}  // namespace crazysim::rt
