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
    if (cmd == kRequestArming && p.size >= 2) {
      supervisor.request_arming(p.data[1] != 0);
    } else if (cmd == kRequestCrashRecovery) {
      supervisor.request_crash_recovery();
    }
  }
}

}  // namespace crazysim::fw
