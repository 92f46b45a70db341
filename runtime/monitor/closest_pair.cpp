#include "runtime/monitor/closest_pair.h"

#include <algorithm>
#include <cmath>

#include "runtime/random/xoshiro256.h"

namespace crazysim::rt {
namespace {

constexpr int kBits = 20;  // cell coordinates per axis: 0 .. 2^20 - 1
constexpr std::int64_t kMaxCoord = (std::int64_t{1} << kBits) - 1;

std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (static_cast<std::uint64_t>(x) << (2 * kBits)) | (static_cast<std::uint64_t>(y) << kBits) |
         static_cast<std::uint64_t>(z);
}

void consider(const std::vector<Eigen::Vector3d>& p, int i, int j, PointPair& best) {
  int a = std::min(i, j), b = std::max(i, j);
  double d = (p[a] - p[b]).norm();
  if (d < best.distance_m ||
      (d == best.distance_m && (a < best.a || (a == best.a && b < best.b)))) {
    best.distance_m = d;
    best.a = a;
    best.b = b;
  }
}

}  // namespace

std::int64_t ClosestPairFinder::slot_of(std::uint64_t key) const {
  const std::uint64_t mask = table_key_.size() - 1;
  std::uint64_t s = splitmix64_finalise(key) & mask;
  while (table_head_[s] != -1 && table_key_[s] != key) s = (s + 1) & mask;
  return static_cast<std::int64_t>(s);
}

bool ClosestPairFinder::pass(const std::vector<Eigen::Vector3d>& p, double cell, PointPair& best) {
  std::fill(table_head_.begin(), table_head_.end(), -1);
  occupied_.clear();
  for (std::size_t k = 0; k < live_.size(); ++k) {
    int i = live_[k];
    Eigen::Vector3d c = (p[i] - origin_m_) / cell;
    std::uint64_t key = pack(static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
                             static_cast<std::int64_t>(c.z()));
    std::int64_t s = slot_of(key);
    if (table_head_[s] == -1) occupied_.push_back(s);
    table_key_[s] = key;
    next_[k] = table_head_[s];
    table_head_[s] = static_cast<int>(k);
  }
  // Each cell against itself and its 13 "forward" neighbours: every pair once.
  for (std::int64_t s : occupied_) {
    const std::uint64_t key = table_key_[s];
    for (int m = table_head_[s]; m != -1; m = next_[m])
      for (int q = next_[m]; q != -1; q = next_[q]) {
        ++evaluations_;
        consider(p, live_[m], live_[q], best);
      }
    const std::int64_t cx = static_cast<std::int64_t>(key >> (2 * kBits));
    const std::int64_t cy = static_cast<std::int64_t>((key >> kBits) & kMaxCoord);
    const std::int64_t cz = static_cast<std::int64_t>(key & kMaxCoord);
    for (std::int64_t dx = 0; dx <= 1; ++dx)
      for (std::int64_t dy = dx ? -1 : 0; dy <= 1; ++dy)
        for (std::int64_t dz = (dx || dy) ? -1 : 1; dz <= 1; ++dz) {
          std::int64_t x = cx + dx, y = cy + dy, z = cz + dz;
          if (y < 0 || z < 0 || x > kMaxCoord || y > kMaxCoord || z > kMaxCoord) continue;
          std::int64_t t = slot_of(pack(x, y, z));
          if (table_head_[t] == -1) continue;
          for (int m = table_head_[s]; m != -1; m = next_[m])
            for (int q = table_head_[t]; q != -1; q = next_[q]) {
              ++evaluations_;
              consider(p, live_[m], live_[q], best);
            }
        }
  }
  return best.distance_m <= cell;
}

PointPair ClosestPairFinder::find(const std::vector<Eigen::Vector3d>& points) {
  evaluations_ = 0;
  PointPair best;
  live_.clear();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) live_.push_back(static_cast<int>(i));
  const std::size_t n = live_.size();
  if (n < 2) return best;
  Eigen::Vector3d lo = points[live_[0]], hi = lo;
  for (int i : live_) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  origin_m_ = lo;
  const double extent = (hi - lo).maxCoeff();
  std::size_t cap = 1;
  while (cap < 2 * n) cap <<= 1;
  table_key_.assign(cap, 0);
  table_head_.assign(cap, -1);
  next_.assign(n, -1);
  // The grid may not have more than 2^20 cells per axis; below that the cell is free.
  const double min_cell = std::max(extent / static_cast<double>(kMaxCoord - 1), 1e-9);
  double cell =
      hint_m_ > 0 ? hint_m_ : std::max(extent / std::cbrt(static_cast<double>(n)), min_cell);
  cell = std::max(cell, min_cell);
  while (!pass(points, cell, best)) {
    if (cell > extent) break;  // cannot happen: one cell holds everything; kept as a guard
    cell *= 2;
  }
  // Next tick: a little more than this answer, so that one pass usually suffices.
  hint_m_ = best.distance_m > 0 ? best.distance_m * 1.5 : 0;
  return best;
}

}  // namespace crazysim::rt
