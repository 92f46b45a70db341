// The closest pair of a set of points in expected O(N) per call: a uniform hash grid
// whose cell is at least the answer, so every pair closer than a cell is found among
// neighbouring cells. The cell starts from the previous call's answer (fleets move
// little between ticks) and doubles until a pair is found within one cell, so the
// result is exact, whatever the layout. Used by the separation signal of 1024 drones.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <limits>
#include <vector>

namespace crazysim::rt {

// The two closest points (indices into the input, a < b) and their distance.
struct PointPair {
  double distance_m = std::numeric_limits<double>::infinity();  // inf when fewer than 2 points
  int a = -1, b = -1;
};

// Owns its scratch buffers and the hint carried from one call to the next.
class ClosestPairFinder {
 public:
  // Exact closest pair; ties go to the smallest (a, b). Non-finite points are ignored.
  PointPair find(const std::vector<Eigen::Vector3d>& points);

  // Distances computed by the last call (to check that the cost stays linear).
  std::int64_t last_evaluations() const { return evaluations_; }

 private:
  // One pass with cells of `cell_m`; true when a pair within one cell was found.
  bool pass(const std::vector<Eigen::Vector3d>& points, double cell_m, PointPair& best);
  std::int64_t slot_of(std::uint64_t key) const;

  double hint_m_ = 0;
  std::int64_t evaluations_ = 0;
  std::vector<int> live_;               // indices of the finite points
  std::vector<std::int64_t> occupied_;  // table slots in use, in insertion order
  std::vector<std::uint64_t> table_key_;
  std::vector<int> table_head_;  // first point of the cell's list, -1 = empty slot
  std::vector<int> next_;        // next point in the same cell
  Eigen::Vector3d origin_m_ = Eigen::Vector3d::Zero();
};

}  // namespace crazysim::rt
