#include "runtime/ground/cflib_packets.h"

#include <cstring>

namespace crazysim::rt::cflib {
namespace {

// Little-endian payload builder, as cflib's struct.pack('<...').
class Payload {
 public:
  Payload& u8(std::uint8_t v) { return raw(&v, 1); }
  Payload& u16(std::uint16_t v) { return raw(&v, 2); }
  Payload& u32(std::uint32_t v) { return raw(&v, 4); }
  Payload& f32(double v) {
    float f = static_cast<float>(v);
    return raw(&f, 4);
  }
  fw::CrtpPacket packet(fw::CrtpPort port, std::uint8_t channel) const {
    return fw::CrtpPacket::make(port, channel, bytes_, n_);
  }

 private:
  Payload& raw(const void* p, std::size_t k) {  // x86 and the Crazyflie are both little-endian
    if (n_ + k <= sizeof(bytes_)) std::memcpy(bytes_ + n_, p, k);
    n_ += k;
    return *this;
  }
  std::uint8_t bytes_[fw::kCrtpMaxPayload] = {};
  std::size_t n_ = 0;
};

constexpr std::uint8_t kHlStop = 3, kHlDefine = 6, kHlTakeoff2 = 7, kHlLand2 = 8,
                       kHlTakeoffVel = 9, kHlLandVel = 10, kHlGoTo2 = 12, kHlStartTraj2 = 13;

fw::CrtpPacket hl(const Payload& p) { return p.packet(fw::CrtpPort::HighLevelCommander, 0); }

}  // namespace

fw::CrtpPacket hl_takeoff(double height_m, double duration_s, std::uint8_t group_mask,
                          bool use_current_yaw, double yaw_rad) {
  return hl(Payload().u8(kHlTakeoff2).u8(group_mask).f32(height_m).f32(yaw_rad)
                .u8(use_current_yaw).f32(duration_s));
}

fw::CrtpPacket hl_land(double height_m, double duration_s, std::uint8_t group_mask,
                       bool use_current_yaw, double yaw_rad) {
  return hl(Payload().u8(kHlLand2).u8(group_mask).f32(height_m).f32(yaw_rad)
                .u8(use_current_yaw).f32(duration_s));
}

fw::CrtpPacket hl_takeoff_with_velocity(double height_m, double velocity_mps, bool relative,
                                        std::uint8_t group_mask) {
  return hl(Payload().u8(kHlTakeoffVel).u8(group_mask).f32(height_m).u8(relative).f32(0)
                .u8(1).f32(velocity_mps));
}

fw::CrtpPacket hl_land_with_velocity(double height_m, double velocity_mps, bool relative,
                                     std::uint8_t group_mask) {
  return hl(Payload().u8(kHlLandVel).u8(group_mask).f32(height_m).u8(relative).f32(0)
                .u8(1).f32(velocity_mps));
}

fw::CrtpPacket hl_go_to(double x_m, double y_m, double z_m, double yaw_rad, double duration_s,
                        bool relative, bool linear, std::uint8_t group_mask) {
  return hl(Payload().u8(kHlGoTo2).u8(group_mask).u8(relative).u8(linear).f32(x_m).f32(y_m)
                .f32(z_m).f32(yaw_rad).f32(duration_s));
}

fw::CrtpPacket hl_stop(std::uint8_t group_mask) {
  return hl(Payload().u8(kHlStop).u8(group_mask));
}

fw::CrtpPacket hl_start_trajectory(std::uint8_t id, double timescale, bool relative_position,
                                   bool relative_yaw, bool reversed, std::uint8_t group_mask) {
  return hl(Payload().u8(kHlStartTraj2).u8(group_mask).u8(relative_position).u8(relative_yaw)
                .u8(reversed).u8(id).f32(timescale));
}

fw::CrtpPacket hl_define_trajectory(std::uint8_t id, std::uint32_t mem_offset,
                                    std::uint8_t pieces) {
  // location 1 = trajectory memory, type 0 = poly4d
  return hl(Payload().u8(kHlDefine).u8(id).u8(1).u8(0).u32(mem_offset).u8(pieces));
}

fw::CrtpPacket setpoint_stop() { return Payload().u8(0).packet(fw::CrtpPort::GenericSetpoint, 0); }

fw::CrtpPacket setpoint_notify_stop(std::uint32_t remain_valid_ms) {
  return Payload().u8(0).u32(remain_valid_ms).packet(fw::CrtpPort::GenericSetpoint, 1);
}

fw::CrtpPacket setpoint_position(double x_m, double y_m, double z_m, double yaw_deg) {
  return Payload().u8(7).f32(x_m).f32(y_m).f32(z_m).f32(yaw_deg)
      .packet(fw::CrtpPort::GenericSetpoint, 0);
}

fw::CrtpPacket setpoint_velocity_world(double vx_mps, double vy_mps, double vz_mps,
                                       double yaw_rate_dps) {
  return Payload().u8(1).f32(vx_mps).f32(vy_mps).f32(vz_mps).f32(yaw_rate_dps)
      .packet(fw::CrtpPort::GenericSetpoint, 0);
}

fw::CrtpPacket setpoint_hover(double vx_mps, double vy_mps, double yaw_rate_dps, double z_m) {
  return Payload().u8(5).f32(vx_mps).f32(vy_mps).f32(yaw_rate_dps).f32(z_m)
      .packet(fw::CrtpPort::GenericSetpoint, 0);
}

fw::CrtpPacket setpoint_rpyt(double roll_deg, double pitch_deg, double yaw_rate_dps,
                             std::uint16_t thrust_pwm) {
  return Payload().f32(roll_deg).f32(-pitch_deg).f32(yaw_rate_dps).u16(thrust_pwm)
      .packet(fw::CrtpPort::Setpoint, 0);
}

}  // namespace crazysim::rt::cflib
