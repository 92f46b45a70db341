#include "runtime/client/packets.h"

#include <cstring>
#include <vector>

namespace crazysim::client::packets {

namespace {

using fw::CrtpPacket;
using fw::CrtpPort;

// Appends little-endian fields to a payload.
class Writer {
 public:
  Writer& u8(std::uint32_t v) { return raw(static_cast<std::uint8_t>(v)); }
  Writer& u16(std::uint32_t v) { return raw(static_cast<std::uint16_t>(v)); }
  Writer& u32(std::uint32_t v) { return raw(v); }
  Writer& f32(double v) { return raw(static_cast<float>(v)); }
  CrtpPacket packet(CrtpPort port, std::uint8_t channel) const {
    return CrtpPacket::make(port, channel, bytes_.data(), bytes_.size());
  }

 private:
  template <typename T>
  Writer& raw(T v) {
    std::uint8_t b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    bytes_.insert(bytes_.end(), b, b + sizeof v);
    return *this;
  }
  std::vector<std::uint8_t> bytes_;
};

enum HlCommand : std::uint8_t {
  kSetGroupMask = 0,
  kStop = 3,
  kDefineTrajectory = 6,
  kTakeoff2 = 7,
  kLand2 = 8,
  kTakeoffWithVelocity = 9,
  kLandWithVelocity = 10,
  kGoTo2 = 12,
  kStartTrajectory2 = 13,
};

CrtpPacket hl(const Writer& w) { return w.packet(CrtpPort::HighLevelCommander, 0); }

CrtpPacket takeoff_or_land(std::uint8_t cmd, double height_m, double duration_s,
                           std::optional<double> yaw_rad, std::uint8_t group_mask) {
  return hl(Writer()
                .u8(cmd)
                .u8(group_mask)
                .f32(height_m)
                .f32(yaw_rad.value_or(0.0))
                .u8(!yaw_rad.has_value())
                .f32(duration_s));
}

CrtpPacket with_velocity(std::uint8_t cmd, double height_m, double velocity_mps, bool relative,
                         std::optional<double> yaw_rad, std::uint8_t group_mask) {
  return hl(Writer()
                .u8(cmd)
                .u8(group_mask)
                .f32(height_m)
                .u8(relative)
                .f32(yaw_rad.value_or(0.0))
                .u8(!yaw_rad.has_value())
                .f32(velocity_mps));
}

CrtpPacket generic(const Writer& w) { return w.packet(CrtpPort::GenericSetpoint, 0); }

}  // namespace

CrtpPacket hl_set_group_mask(std::uint8_t mask) { return hl(Writer().u8(kSetGroupMask).u8(mask)); }
CrtpPacket hl_stop(std::uint8_t group_mask) { return hl(Writer().u8(kStop).u8(group_mask)); }
CrtpPacket hl_takeoff(double height_m, double duration_s, std::optional<double> yaw_rad,
                      std::uint8_t group_mask) {
  return takeoff_or_land(kTakeoff2, height_m, duration_s, yaw_rad, group_mask);
}
CrtpPacket hl_land(double height_m, double duration_s, std::optional<double> yaw_rad,
                   std::uint8_t group_mask) {
  return takeoff_or_land(kLand2, height_m, duration_s, yaw_rad, group_mask);
}
CrtpPacket hl_takeoff_with_velocity(double height_m, double velocity_mps, bool relative,
                                    std::optional<double> yaw_rad, std::uint8_t group_mask) {
  return with_velocity(kTakeoffWithVelocity, height_m, velocity_mps, relative, yaw_rad, group_mask);
}
CrtpPacket hl_land_with_velocity(double height_m, double velocity_mps, bool relative,
                                 std::optional<double> yaw_rad, std::uint8_t group_mask) {
  return with_velocity(kLandWithVelocity, height_m, velocity_mps, relative, yaw_rad, group_mask);
}
CrtpPacket hl_go_to(double x_m, double y_m, double z_m, double yaw_rad, double duration_s,
                    bool relative, bool linear, std::uint8_t group_mask) {
  return hl(Writer()
                .u8(kGoTo2)
                .u8(group_mask)
                .u8(relative)
                .u8(linear)
                .f32(x_m)
                .f32(y_m)
                .f32(z_m)
                .f32(yaw_rad)
                .f32(duration_s));
}
CrtpPacket hl_start_trajectory(std::uint8_t id, double time_scale, bool relative, bool relative_yaw,
                               bool reversed, std::uint8_t group_mask) {
  return hl(Writer()
                .u8(kStartTrajectory2)
                .u8(group_mask)
                .u8(relative)
                .u8(relative_yaw)
                .u8(reversed)
                .u8(id)
                .f32(time_scale));
}
CrtpPacket hl_define_trajectory(std::uint8_t id, std::uint32_t offset, std::uint8_t pieces,
                                std::uint8_t type) {
  return hl(Writer().u8(kDefineTrajectory).u8(id).u8(1).u8(type).u32(offset).u8(pieces));
}

CrtpPacket setpoint_rpyt(double roll_deg, double pitch_deg, double yawrate_dps,
                         std::uint16_t thrust) {
  return Writer()
      .f32(roll_deg)
      .f32(-pitch_deg)
      .f32(yawrate_dps)
      .u16(thrust)
      .packet(CrtpPort::Setpoint, 0);
}
CrtpPacket setpoint_stop() { return generic(Writer().u8(0)); }
CrtpPacket setpoint_velocity_world(double vx, double vy, double vz, double yawrate_dps) {
  return generic(Writer().u8(1).f32(vx).f32(vy).f32(vz).f32(yawrate_dps));
}
CrtpPacket setpoint_zdistance(double roll_deg, double pitch_deg, double yawrate_dps, double z_m) {
  return generic(Writer().u8(2).f32(roll_deg).f32(pitch_deg).f32(yawrate_dps).f32(z_m));
}
CrtpPacket setpoint_hover(double vx, double vy, double yawrate_dps, double z_m) {
  return generic(Writer().u8(5).f32(vx).f32(vy).f32(yawrate_dps).f32(z_m));
}
CrtpPacket setpoint_position(double x, double y, double z, double yaw_deg) {
  return generic(Writer().u8(7).f32(x).f32(y).f32(z).f32(yaw_deg));
}
CrtpPacket notify_setpoints_stop(std::uint32_t remain_valid_ms) {
  return Writer().u8(0).u32(remain_valid_ms).packet(CrtpPort::GenericSetpoint, 1);
}

CrtpPacket ext_position(double x, double y, double z) {
  return Writer().f32(x).f32(y).f32(z).packet(CrtpPort::Localization, 0);
}
CrtpPacket ext_pose(double x, double y, double z, const std::array<double, 4>& q) {
  return Writer().u8(8).f32(x).f32(y).f32(z).f32(q[0]).f32(q[1]).f32(q[2]).f32(q[3]).packet(
      CrtpPort::Localization, 1);
}

}  // namespace crazysim::client::packets
