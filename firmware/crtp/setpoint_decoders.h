// Setpoint packets: the generic commander (port 7) and the legacy RPYT (port 3).
#pragma once

#include <cstdint>

#include "firmware/crtp.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

// Port 7 channel 0 types.
enum GenericSetpointType : std::uint8_t {
  kSetpointStop = 0,
  kSetpointVelocityWorldLegacy = 1,
  kSetpointZDistanceLegacy = 2,
  kSetpointCppmEmu = 3,
  kSetpointAltHold = 4,
  kSetpointHoverLegacy = 5,
  kSetpointFullState = 6,
  kSetpointPosition = 7,
  kSetpointVelocityWorld = 8,
  kSetpointZDistance = 9,
  kSetpointHover = 10,
  kSetpointManual = 11,
};

// Decodes a port-7 channel-0 packet into `sp` (zeroed first). False when the type is
// unknown or the payload has the wrong length (the packet is then dropped).
bool decode_generic_setpoint(const CrtpPacket& p, setpoint_t* sp);

// The legacy RPYT decoder with its thrust lock: thrust stays 0 until one packet with
// thrust 0 has arrived (a safety on the real drone).
class RpytDecoder {
 public:
  // False when the packet is malformed.
  bool decode(const CrtpPacket& p, setpoint_t* sp);
  bool thrust_locked() const { return thrust_locked_; }

 private:
  bool thrust_locked_ = true;
};

}  // namespace crazysim::fw
