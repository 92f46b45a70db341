// CRTP port 4 (memory): ch 0 count and info, ch 1 read, ch 2 write. The simulated drone
// has one memory: the trajectory memory (id 0, type 0x12, 4096 bytes).
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/crtp.h"

namespace crazysim::fw {

struct TrajectoryMemory;

struct MemService {
  enum Channel : std::uint8_t { kInfo = 0, kRead = 1, kWrite = 2 };
  enum InfoCmd : std::uint8_t { kInfoCount = 1, kInfoDetails = 2 };
  static constexpr int kMaxRead = 24;   // 30 - id - addr - status
  static constexpr int kMaxWrite = 25;  // 30 - id - addr
  static void handle(const CrtpPacket& p, TrajectoryMemory& traj, std::vector<CrtpPacket>& out);
};

}  // namespace crazysim::fw
