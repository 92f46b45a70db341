#include "firmware/crtp/platform_service.h"

#include "firmware/crtp/wire.h"
#include "firmware/supervisor.h"

namespace crazysim::fw {

void PlatformService::handle(const CrtpPacket& p, const std::string& device_name,
                             Supervisor& supervisor, std::vector<CrtpPacket>& out) {
  if (p.size < 1) return;
  const std::uint8_t cmd = p.data[0];
  if (p.channel() == kVersionCommand) {
    WireWriter w(p.header);
    w.u8(cmd);
    switch (cmd) {
      case kGetProtocolVersion:
        w.u32(static_cast<std::uint32_t>(kCrtpProtocolVersion));
        break;
      case kGetFirmwareVersion:
        w.bytes(kFirmwareVersion, static_cast<int>(std::string(kFirmwareVersion).size()));
        break;
      case kGetDeviceTypeName: {
        const int n = static_cast<int>(device_name.size() > 29 ? 29 : device_name.size());
        w.bytes(device_name.data(), n);
        break;
      }
      default:
        return;
    }
    out.push_back(w.packet());
  } else if (p.channel() == kPlatformCommand) {
    // platformCommandProcess: every command is answered with the packet as it then is.
    CrtpPacket reply = p;
    if (cmd == kRequestArming) {
      // [1, success, armed]; a packet without the argument only reports the state.
      const bool ok = p.size >= 2 ? supervisor.request_arming(p.data[1] != 0) : false;
      reply.data[1] = ok ? 1 : 0;
      reply.data[2] = supervisor.is_armed() ? 1 : 0;
      reply.size = 3;
    } else if (cmd == kRequestCrashRecovery) {
      const bool ok = supervisor.request_crash_recovery();  // [2, success, not crashed]
      reply.data[1] = ok ? 1 : 0;
      reply.data[2] = supervisor.is_crashed() ? 0 : 1;
      reply.size = 3;
    } else if (cmd == kUserNotification) {
      reply.size = 0;  // the LED sequence is not simulated; the reply is empty
    }
    out.push_back(reply);
  }
}

}  // namespace crazysim::fw
