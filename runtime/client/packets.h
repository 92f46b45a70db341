// The CRTP packets cflib sends for commands, byte for byte (little-endian): the
// high-level commander (port 8, the *_2 forms of protocol >= 10), setpoints (legacy
// RPYT on port 3, generic setpoints on port 7) and external positions (port 6).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "firmware/crtp.h"

namespace crazysim::client::packets {

// --- high-level commander (port 8)
fw::CrtpPacket hl_set_group_mask(std::uint8_t mask);
fw::CrtpPacket hl_stop(std::uint8_t group_mask = 0);
// yaw_rad empty = keep the current yaw (useCurrentYaw).
fw::CrtpPacket hl_takeoff(double height_m, double duration_s, std::optional<double> yaw_rad = {},
                          std::uint8_t group_mask = 0);
fw::CrtpPacket hl_land(double height_m, double duration_s, std::optional<double> yaw_rad = {},
                       std::uint8_t group_mask = 0);
// The with-velocity forms: the duration follows from the distance to fly, |h - z| / v.
fw::CrtpPacket hl_takeoff_with_velocity(double height_m, double velocity_mps, bool relative,
                                        std::optional<double> yaw_rad = {},
                                        std::uint8_t group_mask = 0);
fw::CrtpPacket hl_land_with_velocity(double height_m, double velocity_mps, bool relative,
                                     std::optional<double> yaw_rad = {},
                                     std::uint8_t group_mask = 0);
fw::CrtpPacket hl_go_to(double x_m, double y_m, double z_m, double yaw_rad, double duration_s,
                        bool relative = false, bool linear = false, std::uint8_t group_mask = 0);
fw::CrtpPacket hl_start_trajectory(std::uint8_t id, double time_scale = 1, bool relative = false,
                                   bool relative_yaw = false, bool reversed = false,
                                   std::uint8_t group_mask = 0);
// type 0 = poly4d; location 1 = trajectory memory.
fw::CrtpPacket hl_define_trajectory(std::uint8_t id, std::uint32_t offset, std::uint8_t pieces,
                                    std::uint8_t type = 0);

// --- setpoints
// Legacy RPYT: deg, deg, deg/s, PWM; cflib negates the pitch it is given.
fw::CrtpPacket setpoint_rpyt(double roll_deg, double pitch_deg, double yawrate_dps,
                             std::uint16_t thrust);
fw::CrtpPacket setpoint_stop();
fw::CrtpPacket setpoint_velocity_world(double vx_mps, double vy_mps, double vz_mps,
                                       double yawrate_dps);
fw::CrtpPacket setpoint_zdistance(double roll_deg, double pitch_deg, double yawrate_dps,
                                  double z_m);
fw::CrtpPacket setpoint_hover(double vx_mps, double vy_mps, double yawrate_dps, double z_m);
fw::CrtpPacket setpoint_position(double x_m, double y_m, double z_m, double yaw_deg);
fw::CrtpPacket notify_setpoints_stop(std::uint32_t remain_valid_ms = 0);

// --- localization (port 6)
fw::CrtpPacket ext_position(double x_m, double y_m, double z_m);
fw::CrtpPacket ext_pose(double x_m, double y_m, double z_m, const std::array<double, 4>& q_xyzw);

}  // namespace crazysim::client::packets
