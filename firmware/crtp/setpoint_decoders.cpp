#include "firmware/crtp/setpoint_decoders.h"

#include <cmath>

#include "firmware/crtp/wire.h"
#include "firmware/math_util.h"
#include "firmware/quatcompress.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {

// Payload size (after the type byte) of each generic type; 0 for unknown.
int payload_size(std::uint8_t type) {
  switch (type) {
    case kSetpointStop:
      return 0;
    case kSetpointVelocityWorldLegacy:
    case kSetpointZDistanceLegacy:
    case kSetpointAltHold:
    case kSetpointHoverLegacy:
    case kSetpointPosition:
    case kSetpointVelocityWorld:
    case kSetpointZDistance:
    case kSetpointHover:
      return 16;
    case kSetpointFullState:
      return 28;
    case kSetpointManual:
      return 15;
    default:
      return -1;
  }
}

bool all_finite(const float* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// CPPM emulation: 1000..2000 us channels; sticks map to +-50 deg, +-720/400 deg/s.
bool decode_cppm(const CrtpPacket& p, setpoint_t* sp) {
  WireReader r(p, 1);
  const std::uint8_t header = r.u8();
  const int n_aux = header & 0x0F;
  const bool rate_mode = false;  // flightmode.stabModeRoll/Pitch default: angle
  const std::uint16_t roll = r.u16(), pitch = r.u16(), yaw = r.u16(), thrust = r.u16();
  for (int i = 0; i < n_aux; ++i) r.u16();
  if (!r.ok() || r.remaining() != 0 || n_aux > 10) return false;  // <= 10 aux channels
  auto stick = [](std::uint16_t us) {
    return constrain((static_cast<float>(us) - 1500.0f) / 500.0f, -1.0f, 1.0f);
  };
  if (rate_mode) {
    sp->mode.roll = sp->mode.pitch = modeVelocity;
    sp->attitudeRate.roll = 720.0f * stick(roll);
    sp->attitudeRate.pitch = -720.0f * stick(pitch);
  } else {
    sp->mode.roll = sp->mode.pitch = modeAbs;
    sp->attitude.roll = 50.0f * stick(roll);
    sp->attitude.pitch = -50.0f * stick(pitch);
  }
  sp->mode.yaw = modeVelocity;
  sp->attitudeRate.yaw = -400.0f * stick(yaw);
  const float t = constrain((static_cast<float>(thrust) - 1000.0f) / 1000.0f, 0.0f, 1.0f);
  sp->thrust = t * 65535.0f;
  sp->mode.z = modeDisable;
  return true;
}

}  // namespace

bool decode_generic_setpoint(const CrtpPacket& p, setpoint_t* sp) {
  *sp = setpoint_t{};
  if (p.size < 1) return false;
  const std::uint8_t type = p.data[0];
  if (type == kSetpointCppmEmu) return decode_cppm(p, sp);
  const int n = payload_size(type);
  if (n < 0 || p.size - 1 != n) return false;
  WireReader r(p, 1);
  switch (type) {
    case kSetpointStop:
      return true;  // the zeroed setpoint: motors stop
    case kSetpointVelocityWorldLegacy:
    case kSetpointVelocityWorld: {
      float v[4] = {r.f32(), r.f32(), r.f32(), r.f32()};
      if (!all_finite(v, 4)) return false;
      sp->mode.x = sp->mode.y = sp->mode.z = modeVelocity;
      sp->velocity.x = v[0], sp->velocity.y = v[1], sp->velocity.z = v[2];
      sp->mode.yaw = modeVelocity;
      sp->attitudeRate.yaw = type == kSetpointVelocityWorldLegacy ? -v[3] : v[3];
      return true;
    }
    case kSetpointZDistanceLegacy:
    case kSetpointZDistance: {
      float v[4] = {r.f32(), r.f32(), r.f32(), r.f32()};
      if (!all_finite(v, 4)) return false;
      sp->mode.roll = sp->mode.pitch = modeAbs;
      sp->attitude.roll = v[0], sp->attitude.pitch = v[1];
      sp->mode.yaw = modeVelocity;
      sp->attitudeRate.yaw = type == kSetpointZDistanceLegacy ? -v[2] : v[2];
      sp->mode.z = modeAbs;
      sp->position.z = v[3];
      return true;
    }
    case kSetpointAltHold: {
      float v[4] = {r.f32(), r.f32(), r.f32(), r.f32()};
      if (!all_finite(v, 4)) return false;
      sp->mode.roll = sp->mode.pitch = modeAbs;
      sp->attitude.roll = v[0], sp->attitude.pitch = v[1];
      sp->mode.yaw = modeVelocity;
      sp->attitudeRate.yaw = -v[2];  // a legacy form: negated
      sp->mode.z = modeVelocity;
      sp->velocity.z = v[3];
      return true;
    }
    case kSetpointHoverLegacy:
    case kSetpointHover: {
      float v[4] = {r.f32(), r.f32(), r.f32(), r.f32()};
      if (!all_finite(v, 4)) return false;
      sp->mode.x = sp->mode.y = modeVelocity;
      sp->velocity.x = v[0], sp->velocity.y = v[1];
      sp->velocity_body = true;
      sp->mode.yaw = modeVelocity;
      sp->attitudeRate.yaw = type == kSetpointHoverLegacy ? -v[2] : v[2];
      sp->mode.z = modeAbs;
      sp->position.z = v[3];
      return true;
    }
    case kSetpointFullState: {
      const float x = r.i16() / 1000.0f, y = r.i16() / 1000.0f, z = r.i16() / 1000.0f;
      const float vx = r.i16() / 1000.0f, vy = r.i16() / 1000.0f, vz = r.i16() / 1000.0f;
      const float ax = r.i16() / 1000.0f, ay = r.i16() / 1000.0f, az = r.i16() / 1000.0f;
      const std::uint32_t quat = r.u32();
      const float mrad2deg = 180.0f / (kPi * 1000.0f);
      const float rr = r.i16() * mrad2deg, rp = r.i16() * mrad2deg, ry = r.i16() * mrad2deg;
      sp->mode.x = sp->mode.y = sp->mode.z = modeAbs;
      sp->position.x = x, sp->position.y = y, sp->position.z = z;
      sp->velocity.x = vx, sp->velocity.y = vy, sp->velocity.z = vz;
      sp->acceleration.x = ax, sp->acceleration.y = ay, sp->acceleration.z = az;
      float q[4];
      quat_decompress(quat, q);
      sp->attitudeQuaternion.x = q[0], sp->attitudeQuaternion.y = q[1];
      sp->attitudeQuaternion.z = q[2], sp->attitudeQuaternion.w = q[3];
      sp->mode.quat = modeAbs;
      sp->attitudeRate.roll = rr, sp->attitudeRate.pitch = rp, sp->attitudeRate.yaw = ry;
      sp->mode.roll = sp->mode.pitch = sp->mode.yaw = modeDisable;
      return true;
    }
    case kSetpointPosition: {
      float v[4] = {r.f32(), r.f32(), r.f32(), r.f32()};
      if (!all_finite(v, 4)) return false;
      sp->mode.x = sp->mode.y = sp->mode.z = modeAbs;
      sp->position.x = v[0], sp->position.y = v[1], sp->position.z = v[2];
      sp->mode.yaw = modeAbs;
      sp->attitude.yaw = v[3];
      return true;
    }
    case kSetpointManual: {
      float v[3] = {r.f32(), r.f32(), r.f32()};
      const std::uint16_t thrust = r.u16();
      const bool rate = r.u8() != 0;
      if (!all_finite(v, 3)) return false;
      if (rate) {
        sp->mode.roll = sp->mode.pitch = modeVelocity;
        sp->attitudeRate.roll = v[0], sp->attitudeRate.pitch = v[1];
      } else {
        sp->mode.roll = sp->mode.pitch = modeAbs;
        sp->attitude.roll = v[0], sp->attitude.pitch = v[1];
      }
      sp->mode.yaw = modeVelocity;
      sp->attitudeRate.yaw = v[2];
      sp->mode.z = modeDisable;
      sp->thrust = thrust;
      return true;
    }
    default:
      return false;
  }
}

bool RpytDecoder::decode(const CrtpPacket& p, setpoint_t* sp, bool commander_disabled) {
  *sp = setpoint_t{};
  if (p.size != 14) return false;
  WireReader r(p);
  const float roll = r.f32(), pitch = r.f32(), yaw = r.f32();
  const std::uint16_t thrust = r.u16();
  if (!std::isfinite(roll) || !std::isfinite(pitch) || !std::isfinite(yaw)) return false;
  if (commander_disabled) thrust_locked_ = true;
  if (thrust == 0) thrust_locked_ = false;
  constexpr std::uint16_t kMinThrust = 1000, kMaxThrust = 60000;
  if (thrust_locked_ || thrust < kMinThrust) {
    sp->thrust = 0;
  } else {
    sp->thrust = thrust > kMaxThrust ? kMaxThrust : thrust;
  }
  if (althold) {
    // Thrust becomes a climb rate of +-1 m/s around mid stick.
    if (!alt_mode_set_) alt_mode_set_ = true;
    sp->thrust = 0;
    sp->mode.z = modeVelocity;
    sp->velocity.z = (static_cast<float>(thrust) - 32767.0f) / 32767.0f;
  } else {
    sp->mode.z = modeDisable;
    alt_mode_set_ = false;
  }
  if (poshold) {
    sp->mode.x = sp->mode.y = modeVelocity;
    sp->mode.roll = sp->mode.pitch = modeDisable;
    sp->velocity.x = pitch / 30.0f;
    sp->velocity.y = roll / 30.0f;
  } else if (posSet && thrust != 0) {
    sp->mode.x = sp->mode.y = sp->mode.z = modeAbs;
    sp->mode.roll = sp->mode.pitch = modeDisable;
    sp->mode.yaw = modeAbs;
    sp->position.x = -pitch;
    sp->position.y = roll;
    sp->position.z = thrust / 1000.0f;
    sp->attitude.yaw = yaw;
    sp->thrust = 0;
  } else {
    sp->mode.x = sp->mode.y = modeDisable;
    if (stabModeRoll == kRate) {
      sp->mode.roll = modeVelocity;
      sp->attitudeRate.roll = roll;
    } else {
      sp->mode.roll = modeAbs;
      sp->attitude.roll = roll;
    }
    if (stabModePitch == kRate) {
      sp->mode.pitch = modeVelocity;
      sp->attitudeRate.pitch = pitch;  // cflib sends -pitch
    } else {
      sp->mode.pitch = modeAbs;
      sp->attitude.pitch = pitch;
    }
  }
  if (!posSet) {
    if (stabModeYaw == kRate) {
      sp->attitudeRate.yaw = -yaw;  // the legacy rate input is inverted
      if (yawMode == kPlusMode) {
        // M1 is the front: the roll/pitch command turns by 45 degrees.
        const float c = std::cos(kPi / 4), s = std::sin(kPi / 4);
        const float r0 = sp->attitude.roll, p0 = sp->attitude.pitch;
        sp->attitude.roll = r0 * c - p0 * s;
        sp->attitude.pitch = p0 * c + r0 * s;
      }
      sp->mode.yaw = modeVelocity;
    } else {
      sp->mode.yaw = modeAbs;
      sp->attitude.yaw = yaw;
    }
  }
  return true;
}

void RpytDecoder::register_params(Registry& r) {
  r.add_param("flightmode", "althold", VarType::Uint8, &althold, kParamCore);
  r.add_param("flightmode", "poshold", VarType::Uint8, &poshold, kParamCore);
  r.add_param("flightmode", "posSet", VarType::Uint8, &posSet, kParamCore);
  r.add_param("flightmode", "yawMode", VarType::Uint8, &yawMode);
  r.add_param("flightmode", "stabModeRoll", VarType::Uint8, &stabModeRoll, kParamCore);
  r.add_param("flightmode", "stabModePitch", VarType::Uint8, &stabModePitch, kParamCore);
  r.add_param("flightmode", "stabModeYaw", VarType::Uint8, &stabModeYaw, kParamCore);
}

}  // namespace crazysim::fw
