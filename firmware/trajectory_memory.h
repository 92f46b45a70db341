// The high-level commander's trajectory memory (4096 bytes, memory type 0x12) and the
// trajectory definitions (up to 31) that point into it.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/pptraj.h"

namespace crazysim::fw {

constexpr std::uint32_t kTrajectoryMemorySize = 4096;
constexpr std::uint8_t kTrajectoryMemoryType = 0x12;
constexpr int kNumTrajectoryDefinitions = 31;
constexpr std::uint32_t kPoly4dBytes = 33 * 4;  // 132
constexpr int kMaxTrajectoryPieces = static_cast<int>(kTrajectoryMemorySize / kPoly4dBytes);

enum TrajectoryLocation : std::uint8_t {
  kTrajectoryLocationInvalid = 0,
  kTrajectoryLocationMem = 1
};
enum TrajectoryType : std::uint8_t {
  kTrajectoryTypePoly4d = 0,
  kTrajectoryTypePoly4dCompressed = 1
};

struct TrajectoryDescription {
  std::uint8_t location = kTrajectoryLocationInvalid;
  std::uint8_t type = kTrajectoryTypePoly4d;
  std::uint32_t offset = 0;  // bytes into the memory
  std::uint8_t n_pieces = 0;
};

struct TrajectoryMemory {
  std::array<std::uint8_t, kTrajectoryMemorySize> bytes{};
  std::array<TrajectoryDescription, kNumTrajectoryDefinitions> definitions{};

  // Copies the pieces of a poly4d definition into `out` (at most kMaxTrajectoryPieces).
  // Returns the number of pieces, or -1 if the definition leaves the memory.
  int load_poly4d(const TrajectoryDescription& d, Poly4d* out) const;
};

}  // namespace crazysim::fw
