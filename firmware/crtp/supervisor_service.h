// CRTP port 9 (supervisor): ch 0 state queries (one byte each, 0x0C the u16 bitfield),
// ch 1 commands (arm, crash recovery, emergency stop, emergency-stop watchdog).
// Replies start with 0x80 | command.
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

class Supervisor;

struct SupervisorService {
  enum Channel : std::uint8_t { kInfo = 0, kCommand = 1 };
  enum Cmd : std::uint8_t {
    kArmSystem = 0x01,
    kRecoverSystem = 0x02,
    kEmergencyStop = 0x03,
    kEmergencyStopWatchdog = 0x04,
    kGetStateBitfield = 0x0C,
  };
  static void handle(const CrtpPacket& p, Supervisor& s, std::uint16_t bitfield,
                     std::uint32_t now_ms, std::vector<CrtpPacket>& out);
};

}  // namespace crazysim::fw
