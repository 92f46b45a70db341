#include "runtime/ground/mocap_poses.h"

#include <gtest/gtest.h>

#include "runtime/client/packets.h"
#include "runtime/ground/mocap.h"

namespace crazysim::rt {
namespace {

TEST(MocapPoses, UnpackedPoseAndPosition) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  auto poses =
      decode_mocap_packet(client::packets::ext_pose(1.5, -2, 0.75, {q.x(), q.y(), q.z(), q.w()}));
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].radio_id, -1);
  EXPECT_TRUE(poses[0].has_attitude);
  EXPECT_NEAR((poses[0].position_m - Eigen::Vector3d(1.5, -2, 0.75)).norm(), 0, 1e-6);
  EXPECT_NEAR(poses[0].attitude.angularDistance(q), 0, 1e-6);
  poses = decode_mocap_packet(client::packets::ext_position(1, 2, 3));
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_FALSE(poses[0].has_attitude);
  EXPECT_NEAR(poses[0].position_m.z(), 3, 1e-6);
}

TEST(MocapPoses, PackedFormsFromTheMotionCaptureEncoders) {
  const std::uint8_t ids[4] = {3, 7, 9, 11};
  const float pos[4][3] = {{1.2345f, -0.5f, 1}, {0, 0, 0.25f}, {2, 2, 2}, {-3, 1, 0.5f}};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  const float quat[2][4] = {{0, 0, 0, 1},
                            {static_cast<float>(q.x()), static_cast<float>(q.y()),
                             static_cast<float>(q.z()), static_cast<float>(q.w())}};
  auto poses = decode_mocap_packet(MotionCapture::ext_pose_packed(ids, pos, quat, 2));
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[1].radio_id, 7);
  EXPECT_NEAR(poses[0].position_m.x(), 1.234, 1.1e-3);  // millimetres on the wire
  EXPECT_NEAR(poses[1].attitude.angularDistance(q), 0, 5e-3);
  poses = decode_mocap_packet(MotionCapture::ext_position_packed(ids, pos, 4));
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_EQ(poses[3].radio_id, 11);
  EXPECT_NEAR(poses[3].position_m.x(), -3, 1e-3);
  EXPECT_TRUE(decode_mocap_packet(client::packets::setpoint_stop()).empty());
}

}  // namespace
}  // namespace crazysim::rt
