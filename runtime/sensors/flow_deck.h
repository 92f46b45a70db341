// The Flow deck v2: a downward ToF range sensor (VL53L1x-like, 40 Hz) and an optical-flow
// sensor (PMW3901-like, 100 Hz) looking along the body's -z axis at the floor or at
// whatever of the world's geometry is beneath it.
//
// Flow convention (what SensorInput.flow_dpixel_* carry): the deck's raw counts
// accumulated over flow_dt_s, which are ten times the motion pixels of the Kalman flow
// model (the firmware scales them by its FLOW_RESOLUTION, 0.1):
//   dpixel_x = 10 * dt * Npix / thetapix * (vx_body * R22 / h - omega_y)
//   dpixel_y = 10 * dt * Npix / thetapix * (vy_body * R22 / h + omega_x)
// with Npix 35, thetapix 0.71674 rad, h the height above the surface (at least 0.1 m),
// velocities in the body frame, rates in rad/s.
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/crazyflie.h"
#include "runtime/random/random_stream.h"
#include "runtime/world/drone_dynamics.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

struct FlowDeckConfig {
  int tof_period_ticks = 25;       // 40 Hz
  int flow_period_ticks = 10;      // 100 Hz; 0: no flow sensor (the Z-ranger v2)
  double tof_max_range_m = 4.0;    // no sample beyond (out of range)
  double tof_noise_m = 0.002;      // std dev: this plus ...
  double tof_noise_per_m = 0.005;  // ... this times the range
  double flow_noise_px = 0.25;     // std dev per sample, motion pixels
  double counts_per_pixel = 10;    // raw deck counts per motion pixel
  double npix = 35;
  double thetapix_rad = 0.71674;
};

class FlowDeck {
 public:
  FlowDeck(bool noise, std::uint64_t seed, int drone, const FlowDeckConfig& config = {});

  // Sets tof_* and flow_* of `out` on their ticks (and clears their fresh flags between),
  // looking at the floor and the world's geometry.
  void sample(std::uint64_t tick, const DroneTruth& truth, const Geometry& geometry,
              fw::SensorInput& out);

  // Distance along the body's -z axis from `truth` to the first surface; < 0 if none.
  static double range_to_surface(const DroneTruth& truth, const Geometry& geometry);

 private:
  bool noise_;
  FlowDeckConfig config_;
  RandomStream rng_;
};

}  // namespace crazysim::rt
