#include "runtime/world/spatial_grid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "runtime/random/random_stream.h"

namespace crazysim::rt {
namespace {

TEST(SpatialGrid, FindsExactlyTheDronesOfTheNearbyColumns) {
  RandomStream rng(1, 0, Stream::Wind);
  std::vector<Eigen::Vector3d> pts(500);
  for (auto& p : pts) p = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 3)};
  SpatialGrid grid(0.5);
  grid.build(pts);
  for (int i = 0; i < 50; ++i) {
    std::vector<int> found;
    grid.for_each_near(pts[i], 1, [&](int j) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    EXPECT_TRUE(std::adjacent_find(found.begin(), found.end()) == found.end());  // no repeats
    for (int j = 0; j < static_cast<int>(pts.size()); ++j) {
      const bool close =
          std::abs(std::floor(pts[j].x() / 0.5) - std::floor(pts[i].x() / 0.5)) <= 1 &&
          std::abs(std::floor(pts[j].y() / 0.5) - std::floor(pts[i].y() / 0.5)) <= 1;
      EXPECT_EQ(close, std::binary_search(found.begin(), found.end(), j)) << i << " " << j;
    }
  }
}

}  // namespace
}  // namespace crazysim::rt
