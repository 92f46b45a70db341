#include "firmware/trajectory_memory.h"

#include <cstring>

namespace crazysim::fw {

static_assert(sizeof(Poly4d) == kPoly4dBytes, "Poly4d must match the 33-float wire layout");

int TrajectoryMemory::load_poly4d(const TrajectoryDescription& d, Poly4d* out) const {
  const std::uint64_t end =
      static_cast<std::uint64_t>(d.offset) + static_cast<std::uint64_t>(d.n_pieces) * kPoly4dBytes;
  if (d.n_pieces == 0 || end > kTrajectoryMemorySize) return -1;
  for (int i = 0; i < d.n_pieces; ++i) {
    std::memcpy(&out[i], bytes.data() + d.offset + static_cast<std::uint32_t>(i) * kPoly4dBytes,
                kPoly4dBytes);
  }
  return d.n_pieces;
}

}  // namespace crazysim::fw
