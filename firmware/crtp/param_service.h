// CRTP port 2 as param_task.c / param_logic.c: the param TOC (v2 commands only; u16 ids,
// CRC32), read, write (an unknown id answered [id, 2]; read-only ones silence), and the misc
// channel: set by name, value-updated push, persistent store / get-state / clear over the
// drone's ParamStore, extended type and default value (v1 and the v2 forms with a status
// byte). A write from outside runs the param's callback.
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

class Registry;
class ParamStore;

class ParamService {
 public:
  enum Channel : std::uint8_t { kToc = 0, kRead = 1, kWrite = 2, kMisc = 3 };
  enum TocCmd : std::uint8_t { kTocItemV1 = 0, kTocInfoV1 = 1, kTocItemV2 = 2, kTocInfoV2 = 3 };
  enum MiscCmd : std::uint8_t {
    kSetByName = 0,
    kValueUpdated = 1,
    kGetExtendedType = 2,  // v1: [2, id, ext type] or [2, id, 2]
    kPersistentStore = 3,
    kPersistentGetState = 4,
    kPersistentClear = 5,
    kGetDefaultValue = 6,    // v1: [6, id, value] or [6, id, 2]
    kGetExtendedTypeV2 = 7,  // [7, id, 0, ext type] or [7, id, ENOENT]
    kGetDefaultValueV2 = 8,  // [8, id, 0, value] or [8, id, ENOENT]
  };
  // Persistent get-state's status byte.
  static constexpr std::uint8_t kNotStored = 0, kStored = 1, kNotFound = 2;

  ParamService(Registry& registry, ParamStore& store) : registry_(registry), store_(store) {}
  // At boot: every persistent param takes its stored value (paramLogicStorageInit).
  void load_stored();
  // paramPersistentStoreByVarId: stores param `index`'s current value; false for an unknown
  // index or a param that is not persistent (the firmware stores only PARAM_PERSISTENT ones).
  bool store_persistent(int index);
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
  ParamStore& store_;
  bool crc_ready_ = false;
  std::uint32_t crc_ = 0;
};

}  // namespace crazysim::fw
