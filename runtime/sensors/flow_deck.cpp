#include "runtime/sensors/flow_deck.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crazysim::rt {

FlowDeck::FlowDeck(bool noise, std::uint64_t seed, int drone, const FlowDeckConfig& config)
    : noise_(noise), config_(config), rng_(seed, drone, Stream::Flow) {}

double FlowDeck::range_to_surface(const DroneTruth& truth, const Geometry& geometry) {
  const double r =
      geometry.ray_cast_m(truth.position_m, -(truth.attitude * Eigen::Vector3d::UnitZ()));
  return std::isfinite(r) ? r : -1;
}

void FlowDeck::sample(std::uint64_t tick, const DroneTruth& truth, const Geometry& geometry,
                      fw::SensorInput& out) {
  out.tof_fresh = tick % static_cast<std::uint64_t>(config_.tof_period_ticks) == 0;
  out.flow_fresh = config_.flow_period_ticks > 0 &&
                   tick % static_cast<std::uint64_t>(config_.flow_period_ticks) == 0;
  if (!out.tof_fresh && !out.flow_fresh) return;
  const double range = range_to_surface(truth, geometry);
  if (out.tof_fresh) {
    if (range < 0 || range > config_.tof_max_range_m) {
      // Out of range: a sample with nothing in it (the built-in stack ignores it; the
      // VL53L1x beneath a checkout reads its out-of-range value).
      out.tof_m = std::numeric_limits<float>::infinity();
    } else {
      double r = range;
      if (noise_) r += (config_.tof_noise_m + config_.tof_noise_per_m * range) * rng_.normal();
      out.tof_m = static_cast<float>(std::max(0.0, r));
    }
  }
  if (out.flow_fresh) {
    const Eigen::Matrix3d R = truth.attitude.toRotationMatrix();
    const Eigen::Vector3d v_body = R.transpose() * truth.velocity_mps;
    const double r22 = R(2, 2);
    const double h = std::max(range > 0 ? range * std::max(r22, 0.0) : 0.0, 0.1);
    const double dt = config_.flow_period_ticks * 1e-3;
    const double k = dt * config_.npix / config_.thetapix_rad;
    double px = k * (v_body.x() * r22 / h - truth.omega_body_rps.y());
    double py = k * (v_body.y() * r22 / h + truth.omega_body_rps.x());
    if (noise_) {
      px += config_.flow_noise_px * rng_.normal();
      py += config_.flow_noise_px * rng_.normal();
    }
    out.flow_dpixel_x = static_cast<float>(config_.counts_per_pixel * px);
    out.flow_dpixel_y = static_cast<float>(config_.counts_per_pixel * py);
    out.flow_dt_s = static_cast<float>(dt);
  }
}

}  // namespace crazysim::rt
