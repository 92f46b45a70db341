// Shared by the MPC's tests: the paper's lemniscate and a hover state.
#pragma once

#include "runtime/ground/mpc/model.h"
#include "runtime/ground/trajectory.h"

namespace crazysim::rt::mpc::testing {

// The paper's lemniscate: 1 m radius, 0.75 rad/s, ramped in at 0.1 /s, centred 1 m up.
inline Trajectory lemniscate() {
  dsl::TrajectorySpec s;
  s.kind = dsl::TrajectorySpec::Kind::Lemniscate;
  s.radius_m = 1;
  s.omega_rps = 0.75;
  s.ramp_per_s = 0.1;
  s.offset_m = {0, 0, 1};
  return Trajectory(s);
}

// At rest, level, at (x, y, z) m.
inline State hover_at(double x, double y, double z) {
  State s = State::Zero();
  s.segment<3>(0) = Eigen::Vector3d(x, y, z);
  return s;
}

}  // namespace crazysim::rt::mpc::testing
