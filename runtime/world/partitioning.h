// How a fleet is split into Simbody systems: by its size only, never by the thread
// count, so that the arithmetic is the same on every machine.
#pragma once

#include <utility>
#include <vector>

namespace crazysim::rt {

// Drones per partition at most.
constexpr int kMaxDronesPerPartition = 64;
// From this many drones on, the fleet is split in at least two partitions (two cores).
constexpr int kMinDronesToSplit = 4;

// Contiguous ranges [begin, end) covering 0..drones, sizes differing by at most one.
std::vector<std::pair<int, int>> partition_fleet(int drones);

}  // namespace crazysim::rt
