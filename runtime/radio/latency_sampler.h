// Draws one packet's latency from a profile's latency model (constant, uniform,
// normal clamped at zero, or a recorded histogram: a bin by weight, then uniformly
// inside it), in whole microseconds.
#pragma once

#include <vector>

#include "dsl/scenario.h"
#include "runtime/radio/link_random.h"

namespace crazysim::rt {

class LatencySampler {
 public:
  explicit LatencySampler(const dsl::LatencyModel& model);

  // Draws consumed: constant 0, uniform 1, normal 2, histogram 2 (a bin, a place in it;
  // 1 with exact values, 0 with one exact value).
  dsl::SimTime draw(LinkRandom& random) const;

  // True when every draw is 0 (lets the radio skip work).
  bool always_zero() const { return kind_ == dsl::LatencyModel::Kind::Constant && a_us_ == 0; }

 private:
  dsl::LatencyModel::Kind kind_;
  double a_us_ = 0, b_us_ = 0;
  // Histogram: bins' lower edges and cumulative weights; a draw picks bin i with
  // probability weight_i / total, then a latency uniform in [edge_i, edge_i + bin).
  double bin_us_ = 0;
  std::vector<double> values_us_;
  std::vector<double> cumulative_;
};

}  // namespace crazysim::rt
