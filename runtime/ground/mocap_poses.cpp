#include "runtime/ground/mocap_poses.h"

#include <cstring>

#include "firmware/quatcompress.h"

namespace crazysim::rt {
namespace {

float f32(const std::uint8_t* p) {
  float v;
  std::memcpy(&v, p, 4);
  return v;
}
double mm(const std::uint8_t* p) {
  std::int16_t v;
  std::memcpy(&v, p, 2);
  return v * 1e-3;
}

}  // namespace

std::vector<MocapPose> decode_mocap_packet(const fw::CrtpPacket& packet) {
  std::vector<MocapPose> out;
  if (packet.port() != static_cast<std::uint8_t>(fw::CrtpPort::Localization)) return out;
  const std::uint8_t* d = packet.data.data();
  const int n = packet.size;
  if (packet.channel() == 0 && n >= 12) {  // EXT_POSITION
    MocapPose p;
    p.position_m = {f32(d), f32(d + 4), f32(d + 8)};
    out.push_back(p);
  } else if (packet.channel() == 1 && n >= 1 && d[0] == 8 && n >= 29) {  // EXT_POSE
    MocapPose p;
    p.position_m = {f32(d + 1), f32(d + 5), f32(d + 9)};
    p.attitude = Eigen::Quaterniond(f32(d + 25), f32(d + 13), f32(d + 17), f32(d + 21));
    p.attitude.normalize();
    p.has_attitude = true;
    out.push_back(p);
  } else if (packet.channel() == 1 && n >= 1 && d[0] == 9) {  // EXT_POSE_PACKED
    for (int at = 1; at + 11 <= n; at += 11) {
      MocapPose p;
      p.radio_id = d[at];
      p.position_m = {mm(d + at + 1), mm(d + at + 3), mm(d + at + 5)};
      std::uint32_t comp;
      std::memcpy(&comp, d + at + 7, 4);
      float q[4];
      fw::quat_decompress(comp, q);
      p.attitude = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
      p.attitude.normalize();
      p.has_attitude = true;
      out.push_back(p);
    }
  } else if (packet.channel() == 2) {  // EXT_POSITION_PACKED
    for (int at = 0; at + 7 <= n; at += 7) {
      MocapPose p;
      p.radio_id = d[at];
      p.position_m = {mm(d + at + 1), mm(d + at + 3), mm(d + at + 5)};
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace crazysim::rt
