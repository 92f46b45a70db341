// Reference trajectories for `follow`: evaluates a dsl::TrajectorySpec at a time since
// the follow started (position, velocity, acceleration, yaw), and reads Crazyswarm-style
// polynomial CSV files. SI units, world frame (x forward, y left, z up).
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/scenario.h"

namespace crazysim::rt {

// The reference at one instant.
struct TrajectoryPoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  double yaw_rad = 0;
};

// One piece of a piecewise polynomial: coefficients c0..c7 (constant first) per axis,
// evaluated on [0, duration_s]. The layout of the firmware's poly4d and of Crazyswarm's CSV.
struct PolyPiece {
  double duration_s = 0;
  double x[8] = {}, y[8] = {}, z[8] = {}, yaw[8] = {};  // m (yaw rad), per power of s
};

// A trajectory that cannot be built (bad CSV, too few waypoints). The message says where.
class TrajectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses a Crazyswarm-style CSV: header lines, then one piece per row (blank lines and
// lines starting with '#' are skipped):
// duration, x^0..x^7, y^0..y^7, z^0..z^7, yaw^0..yaw^7 (33 numbers). `name` names the
// source in error messages ("file.csv:3: ...").
std::vector<PolyPiece> parse_poly_csv(const std::string& text, const std::string& name);

// Evaluates a trajectory. `start_m` (the language's `from P`) moves it, offset included, so
// that it starts at P: the offset becomes P minus the start it had. `offset` (the
// language's `center`, plus any `+ (x, y, z) m`) is
// the centre of the closed shapes: circle and tilted circle centre + (r cos a, r sin a,
// rise sin a) (the paper's x = a cos(w t) - a is the same circle with its centre at
// (-a, 0)), lemniscate centre + (r sin a, r sin a cos a) (eq. 3, starting at its crossing),
// helix centre + (r cos a, r sin a, rise a / 2 pi). `phase` moves the start along the same
// curve. The angle a is the integral of the (ramped) angular rate, so that position,
// velocity and acceleration are consistent:
//   omega(t) = omega_max tanh(k t),  a(t) = phase + omega_max ln(cosh(k t)) / k  (ramp k > 0),
//   a(t) = phase + omega_max t  (no ramp).
// (The paper writes sin(omega(t) t) with the reference velocity omega cos(omega t), which is
// not the derivative of that position while omega ramps; the integral is.)
class Trajectory {
 public:
  // Builds the evaluator. Relative CSV paths are resolved against `base_dir` (the scenario's
  // folder; "" = the working directory). Throws TrajectoryError on bad input.
  explicit Trajectory(const dsl::TrajectorySpec& spec, const std::string& base_dir = "");

  // The reference at `t_s` seconds since the follow started (clamped at 0; after the end of
  // a finite trajectory it holds the end point at rest).
  TrajectoryPoint at(double t_s) const;

  // Seconds until the end; 0 for periodic shapes, which never end.
  double duration_s() const { return duration_s_; }

  // The pieces of a polynomial trajectory (empty for other kinds), offset applied.
  const std::vector<PolyPiece>& pieces() const { return pieces_; }

  const dsl::TrajectorySpec& spec() const { return spec_; }

 private:
  void build(const std::string& base_dir);  // from spec_ (its offset as it is)
  TrajectoryPoint periodic(double t_s) const;
  TrajectoryPoint segments(double t_s) const;
  TrajectoryPoint polynomial(double t_s) const;

  dsl::TrajectorySpec spec_;
  double duration_s_ = 0;
  std::vector<Eigen::Vector3d> points_m_;  // line / waypoints, offset applied
  std::vector<double> segment_end_s_;      // cumulative segment end times
  std::vector<PolyPiece> pieces_;
};

// Samples `traj` into 7th-order pieces of `piece_s` seconds each that match position,
// velocity, acceleration and jerk (by central difference) at both ends, for onboard upload
// of shapes that are not polynomials. Covers [0, duration_s].
std::vector<PolyPiece> sample_to_pieces(const Trajectory& traj, double duration_s, double piece_s);

// Evaluates one piece at s in [0, duration] (clamped): position, velocity, acceleration, yaw.
TrajectoryPoint eval_piece(const PolyPiece& piece, double s);

}  // namespace crazysim::rt
