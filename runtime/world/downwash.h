// The wake of a drone pushes down on drones below it: strongest straight below and close,
// spreading and fading with the vertical distance. A fitted engineering model: about a
// third of the lower drone's weight at 0.2 m straight under a hovering Crazyflie, a tenth
// at 0.5 m, nothing beyond 1 m or a few wake widths sideways.
#pragma once

#include <cmath>

namespace crazysim::rt {

struct DownwashModel {
  double strength = 0.5;     // share of the upper drone's thrust felt right under it
  double fade_m = 0.25;      // vertical distance at which it has halved
  double width_m = 0.04;     // wake width (std dev) at the rotor plane
  double spread = 0.15;      // growth of the wake width per metre below
  double max_depth_m = 1.0;  // no effect further below
  double min_depth_m = 0.01;

  // Downward force (N) on a drone `depth_m` below and `offset_m` sideways of a drone
  // whose rotors push `thrust_N` in all.
  double force_N(double thrust_N, double depth_m, double offset_m) const {
    if (depth_m < min_depth_m || depth_m > max_depth_m || thrust_N <= 0) return 0;
    const double sigma = width_m + spread * depth_m;
    if (offset_m > 3 * sigma) return 0;
    const double fade = 1 / (1 + (depth_m / fade_m) * (depth_m / fade_m));
    return strength * thrust_N * fade * std::exp(-0.5 * (offset_m * offset_m) / (sigma * sigma));
  }
  // How far sideways the wake can reach.
  double max_offset_m() const { return 3 * (width_m + spread * max_depth_m); }
};

}  // namespace crazysim::rt
