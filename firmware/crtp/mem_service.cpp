#include "firmware/crtp/mem_service.h"

#include <cstring>

#include "firmware/crtp/errno_codes.h"
#include "firmware/crtp/wire.h"
#include "firmware/trajectory_memory.h"

namespace crazysim::fw {

namespace {
constexpr std::uint8_t kMemCount = 1;
constexpr std::uint8_t kTrajectoryMemId = 0;
}  // namespace

void MemService::handle(const CrtpPacket& p, TrajectoryMemory& traj, std::vector<CrtpPacket>& out) {
  WireReader r(p);
  WireWriter w(p.header);
  switch (p.channel()) {
    case kInfo: {
      const std::uint8_t cmd = r.u8();
      if (!r.ok()) return;
      if (cmd == kInfoCount) {
        w.u8(kInfoCount).u8(kMemCount);
      } else if (cmd == kInfoDetails) {
        const std::uint8_t id = r.u8();
        if (!r.ok()) return;
        w.u8(kInfoDetails).u8(id);
        if (id == kTrajectoryMemId) {
          const std::uint8_t serial[8] = {0, 0, 0, 0, 0, 0, 0, 0};
          w.u8(kTrajectoryMemoryType).u32(kTrajectoryMemorySize).bytes(serial, 8);
        }
      } else {
        return;
      }
      out.push_back(w.packet());
      break;
    }
    case kRead: {
      const std::uint8_t id = r.u8();
      const std::uint32_t addr = r.u32();
      const std::uint8_t len = r.u8();
      if (!r.ok()) return;
      w.u8(id).u32(addr);
      const std::uint64_t end = static_cast<std::uint64_t>(addr) + len;
      if (id != kTrajectoryMemId || len > kMaxRead || end > kTrajectoryMemorySize) {
        w.u8(kEIO);
      } else {
        w.u8(0).bytes(traj.bytes.data() + addr, len);
      }
      out.push_back(w.packet());
      break;
    }
    case kWrite: {
      const std::uint8_t id = r.u8();
      const std::uint32_t addr = r.u32();
      if (!r.ok()) return;
      const int len = r.remaining();
      w.u8(id).u32(addr);
      const std::uint64_t end = static_cast<std::uint64_t>(addr) + static_cast<unsigned>(len);
      if (id != kTrajectoryMemId || len > kMaxWrite || end > kTrajectoryMemorySize) {
        w.u8(kEIO);
      } else {
        std::memcpy(traj.bytes.data() + addr, p.data.data() + r.pos(),
                    static_cast<std::size_t>(len));
        w.u8(0);
      }
      out.push_back(w.packet());
      break;
    }
    default:
      break;
  }
}

}  // namespace crazysim::fw
