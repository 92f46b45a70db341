#include "runtime/ground/mpc/rpyt.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "runtime/client/packets.h"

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
  return client::packets::setpoint_rpyt(roll_deg, pitch_deg, yawrate_dps, thrust);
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
  return client::packets::notify_setpoints_stop(remain_valid_ms);
}

}  // namespace crazysim::rt::mpc
