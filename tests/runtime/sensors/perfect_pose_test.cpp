#include "runtime/sensors/perfect_pose.h"

#include <gtest/gtest.h>

namespace crazysim::rt {
namespace {

// The firmware takes the quaternion as (x, y, z, w), as the localization packets carry it.
TEST(PerfectPose, CopiesTheTruthInTheFirmwaresOrder) {
  DroneTruth t;
  t.position_m = {1, 2, 3};
  t.velocity_mps = {0.1, 0.2, 0.3};
  t.omega_body_rps = {-1, -2, -3};
  t.attitude = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);  // w, x, y, z
  const fw::TruePose p = perfect_pose(t);
  EXPECT_FLOAT_EQ(p.pos_m[2], 3.0f);
  EXPECT_FLOAT_EQ(p.vel_mps[1], 0.2f);
  EXPECT_FLOAT_EQ(p.omega_rps[0], -1.0f);
  EXPECT_FLOAT_EQ(p.quat[0], 0.5f);
  EXPECT_FLOAT_EQ(p.quat[1], -0.5f);
  EXPECT_FLOAT_EQ(p.quat[2], 0.5f);
  EXPECT_FLOAT_EQ(p.quat[3], 0.5f);
}

}  // namespace
}  // namespace crazysim::rt
