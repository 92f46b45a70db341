#include "runtime/world/partitioning.h"

#include <algorithm>

namespace crazysim::rt {

std::vector<std::pair<int, int>> partition_fleet(int drones) {
  std::vector<std::pair<int, int>> out;
  if (drones <= 0) return out;
  int parts = (drones + kMaxDronesPerPartition - 1) / kMaxDronesPerPartition;
  if (drones >= kMinDronesToSplit) parts = std::max(parts, 2);
  int begin = 0;
  for (int p = 0; p < parts; ++p) {
    const int size = drones / parts + (p < drones % parts ? 1 : 0);
    out.emplace_back(begin, begin + size);
    begin += size;
  }
  return out;
}

}  // namespace crazysim::rt
