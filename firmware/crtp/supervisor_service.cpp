#include "firmware/crtp/supervisor_service.h"

#include "firmware/crtp/wire.h"
#include "firmware/supervisor.h"

namespace crazysim::fw {

void SupervisorService::handle(const CrtpPacket& p, Supervisor& s, std::uint16_t bitfield,
                               std::uint32_t now_ms, std::vector<CrtpPacket>& out) {
  if (p.size < 1) return;
  const std::uint8_t cmd = p.data[0];
  WireWriter w(p.header);
  w.u8(static_cast<std::uint8_t>(0x80 | cmd));
  if (p.channel() == kInfo) {
    if (cmd >= 0x01 && cmd <= 0x0B) {
      w.u8(static_cast<std::uint8_t>((bitfield >> (cmd - 1)) & 1u));
    } else if (cmd == kGetStateBitfield) {
      w.u16(bitfield);
    } else {
      return;
    }
    out.push_back(w.packet());
  } else if (p.channel() == kCommand) {
    switch (cmd) {
      case kArmSystem: {
        if (p.size < 2) return;
        const bool ok = s.request_arming(p.data[1] != 0);
        w.u8(ok).u8(s.is_armed());
        out.push_back(w.packet());
        break;
      }
      case kRecoverSystem: {
        const bool ok = s.request_crash_recovery();
        w.u8(ok).u8(!s.is_crashed() || ok);
        out.push_back(w.packet());
        break;
      }
      case kEmergencyStop:
        s.request_emergency_stop();
        break;
      case kEmergencyStopWatchdog:
        s.renew_emergency_stop_watchdog(now_ms);
        break;
      default:
        break;
    }
  }
}

}  // namespace crazysim::fw
