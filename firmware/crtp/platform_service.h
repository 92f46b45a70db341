// CRTP port 13 (platform) as platformservice.c: ch 0 platform commands (arming and crash
// recovery answered [cmd, success, state], the others echoed), ch 1 version queries (protocol
// 12, firmware version, device type name), ch 2 the app channel (crtp/app_channel.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

constexpr std::int32_t kCrtpProtocolVersion = 12;
constexpr const char* kFirmwareVersion = "2026.08 (crazysim)";

class Supervisor;

struct PlatformService {
  enum Channel : std::uint8_t { kPlatformCommand = 0, kVersionCommand = 1, kAppChannel = 2 };
  enum VersionCmd : std::uint8_t {
    kGetProtocolVersion = 0,
    kGetFirmwareVersion = 1,
    kGetDeviceTypeName = 2
  };
  enum PlatformCmd : std::uint8_t {
    kSetContWave = 0,
    kRequestArming = 1,
    kRequestCrashRecovery = 2,
    kUserNotification = 3
  };
  static void handle(const CrtpPacket& p, const std::string& device_name, Supervisor& supervisor,
                     std::vector<CrtpPacket>& out);
};

}  // namespace crazysim::fw
