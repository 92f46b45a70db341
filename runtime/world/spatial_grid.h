// Drones binned by vertical column (x, y cells) for the cross-drone effects: downwash
// and collisions look only at nearby columns. Rebuilt every tick from the snapshot,
// without allocating once the fleet's size is known.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <vector>

namespace crazysim::rt {

class SpatialGrid {
 public:
  explicit SpatialGrid(double cell_m) : cell_m_(cell_m) {}

  // Bins the points (one per drone); non-finite points are left out.
  void build(const std::vector<Eigen::Vector3d>& points) {
    const std::size_t n = points.size();
    std::size_t buckets = 16;
    while (buckets < 2 * n) buckets *= 2;
    mask_ = buckets - 1;
    start_.assign(buckets + 1, 0);
    items_.resize(n);
    col_x_.resize(n);
    col_y_.resize(n);
    bucket_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool ok =
          points[i].allFinite() && std::abs(points[i].x()) < 1e6 && std::abs(points[i].y()) < 1e6;
      col_x_[i] = ok ? column(points[i].x()) : INT32_MIN;
      col_y_[i] = ok ? column(points[i].y()) : INT32_MIN;
      bucket_of_[i] = ok ? bucket(col_x_[i], col_y_[i]) : buckets;  // past the end: no bucket
      if (ok) ++start_[bucket_of_[i] + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
    fill_ = start_;
    for (std::size_t i = 0; i < n; ++i)
      if (bucket_of_[i] < buckets) items_[fill_[bucket_of_[i]]++] = static_cast<int>(i);
  }

  // Calls fn(j) for every drone j whose column is within `reach` columns of p's column.
  template <class Fn>
  void for_each_near(const Eigen::Vector3d& p, int reach, Fn&& fn) const {
    if (start_.size() < 2) return;
    const int cx = column(p.x()), cy = column(p.y());
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy) {
        const std::size_t b = bucket(cx + dx, cy + dy);
        for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
          const int j = items_[k];
          // Different columns can share a bucket: take only the one asked for.
          if (col_x_[j] == cx + dx && col_y_[j] == cy + dy) fn(j);
        }
      }
  }

  double cell_m() const { return cell_m_; }

 private:
  int column(double v) const { return static_cast<int>(std::floor(v / cell_m_)); }
  std::size_t bucket(int x, int y) const {
    const std::uint64_t h =
        static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) * 0x9E3779B97F4A7C15ull ^
        static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) * 0xC2B2AE3D27D4EB4Full;
    return static_cast<std::size_t>(h >> 29) & mask_;
  }

  double cell_m_;
  std::size_t mask_ = 0;
  std::vector<std::size_t> start_, fill_;
  std::vector<int> items_;
  std::vector<int> col_x_, col_y_;
  std::vector<std::size_t> bucket_of_;
};

}  // namespace crazysim::rt
