// The poses inside the motion-capture packets the ground station sends (port 6: EXT_POSE,
// EXT_POSITION, EXT_POSE_PACKED, EXT_POSITION_PACKED), so that ground-station controllers
// run on exactly the frames the drones get: with the mocap's noise and latency, and the
// millimetre / compressed-quaternion quantization of the packed forms.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::rt {

struct MocapPose {
  int radio_id = -1;  // the packed entry's id; -1 for the unpacked forms (one drone)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  bool has_attitude = false;  // false for the position-only forms
};

// Every pose in one localization packet; none for other packets or malformed ones.
std::vector<MocapPose> decode_mocap_packet(const fw::CrtpPacket& packet);

}  // namespace crazysim::rt
