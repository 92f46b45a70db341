// Setpoint packets: the generic commander (port 7) and the legacy RPYT (port 3).
#pragma once

#include <cstdint>

#include "firmware/crtp.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class Registry;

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

// The legacy RPYT decoder (crtp_commander_rpyt.c) with its thrust lock (thrust stays 0 until
// one packet with thrust 0 has arrived; the lock closes again while the commander is
// disabled) and its flight modes, the params flightmode.*: althold (thrust stick = climb
// rate), poshold (sticks = velocity), posSet (sticks = position), stabModeRoll/Pitch/Yaw
// (0 rate, 1 angle) and yawMode (1 plus: M1 is the front).
class RpytDecoder {
 public:
  enum StabMode : std::uint8_t { kRate = 0, kAngle = 1 };
  enum YawMode : std::uint8_t { kCarefree = 0, kPlusMode = 1, kXMode = 2 };
  // False when the packet is malformed. `commander_disabled`: no setpoint source is active.
  bool decode(const CrtpPacket& p, setpoint_t* sp, bool commander_disabled = false);
  bool thrust_locked() const { return thrust_locked_; }
  void register_params(Registry& r);

  std::uint8_t althold = 0, poshold = 0, posSet = 0;
  std::uint8_t yawMode = kXMode;
  std::uint8_t stabModeRoll = kAngle, stabModePitch = kAngle, stabModeYaw = kRate;

 private:
  bool thrust_locked_ = true;
  bool alt_mode_set_ = false;
};

}  // namespace crazysim::fw
