// "Perfect positioning", as the reference simulator does it: the drone's true pose from the
// world, in the form the firmware takes it straight into its estimator (no radio, no noise).
#pragma once

#include "firmware/crazyflie.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

inline fw::TruePose perfect_pose(const DroneTruth& t) {
  fw::TruePose p;
  for (int k = 0; k < 3; ++k) {
    p.pos_m[k] = static_cast<float>(t.position_m[k]);
    p.vel_mps[k] = static_cast<float>(t.velocity_mps[k]);
    p.omega_rps[k] = static_cast<float>(t.omega_body_rps[k]);
  }
  p.quat[0] = static_cast<float>(t.attitude.x());
  p.quat[1] = static_cast<float>(t.attitude.y());
  p.quat[2] = static_cast<float>(t.attitude.z());
  p.quat[3] = static_cast<float>(t.attitude.w());
  return p;
}

}  // namespace crazysim::rt
