// The CRTP packets a ground station sends, byte for byte as the stock cflib builds
// them (high-level commander, generic setpoints, legacy RPYT). The timeline player,
// the MPC and the C++ client all encode through these functions.
#pragma once

#include <cstdint>

#include "firmware/crtp.h"

namespace crazysim::rt::cflib {

// High-level commander (port 8, channel 0). Heights and positions in m, yaw in rad,
// durations in s, velocities in m/s. group_mask 0 = every drone.
fw::CrtpPacket hl_takeoff(double height_m, double duration_s, std::uint8_t group_mask = 0,
                          bool use_current_yaw = true, double yaw_rad = 0);
fw::CrtpPacket hl_land(double height_m, double duration_s, std::uint8_t group_mask = 0,
                       bool use_current_yaw = true, double yaw_rad = 0);
fw::CrtpPacket hl_takeoff_with_velocity(double height_m, double velocity_mps, bool relative,
                                        std::uint8_t group_mask = 0);
fw::CrtpPacket hl_land_with_velocity(double height_m, double velocity_mps, bool relative,
                                     std::uint8_t group_mask = 0);
fw::CrtpPacket hl_go_to(double x_m, double y_m, double z_m, double yaw_rad, double duration_s,
                        bool relative, bool linear, std::uint8_t group_mask = 0);
fw::CrtpPacket hl_stop(std::uint8_t group_mask = 0);
fw::CrtpPacket hl_start_trajectory(std::uint8_t id, double timescale, bool relative_position,
                                   bool relative_yaw, bool reversed, std::uint8_t group_mask = 0);
fw::CrtpPacket hl_define_trajectory(std::uint8_t id, std::uint32_t mem_offset,
                                    std::uint8_t pieces);

// Generic setpoints (port 7). Angles in deg, rates in deg/s as cflib takes them.
fw::CrtpPacket setpoint_stop();
fw::CrtpPacket setpoint_notify_stop(std::uint32_t remain_valid_ms = 0);
fw::CrtpPacket setpoint_position(double x_m, double y_m, double z_m, double yaw_deg);
fw::CrtpPacket setpoint_velocity_world(double vx_mps, double vy_mps, double vz_mps,
                                       double yaw_rate_dps);
fw::CrtpPacket setpoint_hover(double vx_mps, double vy_mps, double yaw_rate_dps, double z_m);

// Legacy roll/pitch/yawrate/thrust (port 3); cflib sends -pitch.
fw::CrtpPacket setpoint_rpyt(double roll_deg, double pitch_deg, double yaw_rate_dps,
                             std::uint16_t thrust_pwm);

}  // namespace crazysim::rt::cflib
