// CRTP port 2: the param TOC (v2, u16 ids, CRC32), read, write, and the misc channel
// (set by name, value-updated push, persistent store/get/clear, extended type, default).
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

class Registry;

class ParamService {
 public:
  enum Channel : std::uint8_t { kToc = 0, kRead = 1, kWrite = 2, kMisc = 3 };
  enum TocCmd : std::uint8_t { kTocItemV1 = 0, kTocInfoV1 = 1, kTocItemV2 = 2, kTocInfoV2 = 3 };
  enum MiscCmd : std::uint8_t {
    kSetByName = 0,
    kValueUpdated = 1,
    kPersistentStore = 3,
    kPersistentGetState = 4,
    kPersistentClear = 5,
    kGetExtendedType = 7,
    kGetDefaultValue = 8,
  };

  explicit ParamService(Registry& registry) : registry_(registry) {}
  // Handles one port-2 packet; replies go to `out`.
  void handle(const CrtpPacket& p, std::vector<CrtpPacket>& out);
  // The firmware changed a param itself: push [1, u16 id, value] to the client.
  void push_value_updated(int index, std::vector<CrtpPacket>& out) const;

 private:
  void toc(const CrtpPacket& p, std::vector<CrtpPacket>& out);
  void read(const CrtpPacket& p, std::vector<CrtpPacket>& out);
  void write(const CrtpPacket& p, std::vector<CrtpPacket>& out);
  void misc(const CrtpPacket& p, std::vector<CrtpPacket>& out);
  Registry& registry_;
  bool crc_ready_ = false;
  std::uint32_t crc_ = 0;
};

}  // namespace crazysim::fw
