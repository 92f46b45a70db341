// What the MPC sends: legacy attitude setpoints (CRTP port 3, channel 0) as cflib's
// send_setpoint builds them, the meta command notifySetpointsStop, and the map from
// collective thrust (N) to the thrust PWM that the packet carries.
#pragma once

#include <cstdint>

#include "firmware/crtp.h"

namespace crazysim::rt::mpc {

// Collective thrust -> PWM.
//  - Firmware: the firmware's battery compensation treats PWM as a share of THRUST_MAX per
//    motor (0.12 N for the 2.1 propellers, 0.18 N with the thrust upgrade), and the
//    simulated motors deliver it: PWM = (F / 4) / THRUST_MAX * 65535. Matches this
//    simulator's drone; the default.
//  - Authors: the paper's code, from CrazySim's Gazebo rotor model: rotor speed
//    7460.8 sqrt(F / 4) rad/s, PWM = 24.5307 (speed - 380.8359).
// The two agree within 3 % near hover (0.27-0.28 N) and differ by up to 20 % at the ends.
enum class ThrustMap { Firmware, Authors };

struct ThrustMapConfig {
  ThrustMap kind = ThrustMap::Firmware;
  double thrust_max_per_motor_n = 0.12;  // firmware map: THRUST_MAX of the platform
};

// PWM for a collective thrust, clamped to what a legacy setpoint carries (0..60000).
std::uint16_t thrust_to_pwm(double thrust_n, const ThrustMapConfig& map);
// The same without clamping, as a double (for tests and docs).
double thrust_to_pwm_raw(double thrust_n, const ThrustMapConfig& map);

// The packet cflib's send_setpoint(roll, pitch, yawrate, thrust) sends: roll deg, pitch deg
// (sent negated, as cflib does: the firmware's legacy frame), yaw rate deg/s (passed as
// given; the firmware negates it, so positive is clockwise seen from above), thrust PWM.
fw::CrtpPacket cflib_setpoint(float roll_deg, float pitch_deg, float yawrate_dps,
                              std::uint16_t thrust);

// The same from the model's angles (ZYX, rad; positive pitch tilts thrust to +x) and a
// yaw rate counter-clockwise positive (rad/s), as the MPC produces them.
fw::CrtpPacket attitude_setpoint(double roll_rad, double pitch_rad, double yaw_rate_rps,
                                 std::uint16_t thrust);

// notifySetpointsStop (port 7, channel 1, type 0, u32 remain valid ms): hands control back
// to the high-level commander.
fw::CrtpPacket notify_setpoints_stop(std::uint32_t remain_valid_ms = 0);

}  // namespace crazysim::rt::mpc
