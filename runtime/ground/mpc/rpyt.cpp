#include "runtime/ground/mpc/rpyt.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace crazysim::rt::mpc {

double thrust_to_pwm_raw(double thrust_n, const ThrustMapConfig& map) {
  const double per_motor = std::max(0.0, thrust_n) / 4;
  if (map.kind == ThrustMap::Authors) return 24.5307 * (7460.8 * std::sqrt(per_motor) - 380.8359);
  return per_motor / map.thrust_max_per_motor_n * 65535.0;
}

std::uint16_t thrust_to_pwm(double thrust_n, const ThrustMapConfig& map) {
  const double pwm = thrust_to_pwm_raw(thrust_n, map);
  if (!std::isfinite(pwm)) return 0;
  return static_cast<std::uint16_t>(std::lround(std::clamp(pwm, 0.0, 60000.0)));
}

fw::CrtpPacket cflib_setpoint(float roll_deg, float pitch_deg, float yawrate_dps,
                              std::uint16_t thrust) {
  std::uint8_t b[14];
  const float pitch = -pitch_deg;
  std::memcpy(b, &roll_deg, 4);
  std::memcpy(b + 4, &pitch, 4);
  std::memcpy(b + 8, &yawrate_dps, 4);
  b[12] = static_cast<std::uint8_t>(thrust & 0xFF);
  b[13] = static_cast<std::uint8_t>(thrust >> 8);
  return fw::CrtpPacket::make(fw::CrtpPort::Setpoint, 0, b, sizeof b);
}

fw::CrtpPacket attitude_setpoint(double roll_rad, double pitch_rad, double yaw_rate_rps,
                                 std::uint16_t thrust) {
  constexpr double kToDeg = 57.29577951308232;
  // cflib's yaw rate is clockwise-positive (the firmware negates it to its own frame).
  return cflib_setpoint(static_cast<float>(roll_rad * kToDeg),
                        static_cast<float>(pitch_rad * kToDeg),
                        static_cast<float>(-yaw_rate_rps * kToDeg), thrust);
}

fw::CrtpPacket notify_setpoints_stop(std::uint32_t remain_valid_ms) {
  std::uint8_t b[5] = {0, static_cast<std::uint8_t>(remain_valid_ms & 0xFF),
                       static_cast<std::uint8_t>((remain_valid_ms >> 8) & 0xFF),
                       static_cast<std::uint8_t>((remain_valid_ms >> 16) & 0xFF),
                       static_cast<std::uint8_t>((remain_valid_ms >> 24) & 0xFF)};
  return fw::CrtpPacket::make(fw::CrtpPort::GenericSetpoint, 1, b, sizeof b);
}

}  // namespace crazysim::rt::mpc
