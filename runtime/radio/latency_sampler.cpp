#include "runtime/radio/latency_sampler.h"

#include <algorithm>
#include <cmath>

namespace crazysim::rt {

namespace {
dsl::SimTime to_us(double us) {
  if (!(us > 0)) return 0;  // negative and NaN latencies mean "no delay"
  return static_cast<dsl::SimTime>(std::llround(us));
}
}  // namespace

LatencySampler::LatencySampler(const dsl::LatencyModel& model) : kind_(model.kind) {
  a_us_ = model.a_s * 1e6;
  b_us_ = model.b_s * 1e6;
  if (kind_ == dsl::LatencyModel::Kind::Histogram) {
    bin_us_ = std::max(0.0, model.histogram_bin_s * 1e6);
    double total = 0;
    for (const auto& [latency_s, weight] : model.histogram) {
      if (!(weight > 0)) continue;  // zero or negative weights never occur
      total += weight;
      values_us_.push_back(latency_s * 1e6);
      cumulative_.push_back(total);
    }
    // An empty histogram is a constant zero latency.
    if (values_us_.empty()) {
      kind_ = dsl::LatencyModel::Kind::Constant;
      a_us_ = 0;
    }
  }
}

dsl::SimTime LatencySampler::draw(LinkRandom& random) const {
  switch (kind_) {
    case dsl::LatencyModel::Kind::Constant:
      return to_us(a_us_);
    case dsl::LatencyModel::Kind::Uniform:
      return to_us(a_us_ + (b_us_ - a_us_) * random.uniform());
    case dsl::LatencyModel::Kind::Normal:
      return to_us(a_us_ + b_us_ * random.normal());
    case dsl::LatencyModel::Kind::Histogram: {
      std::size_t i = 0;
      if (values_us_.size() > 1) {
        const double u = random.uniform() * cumulative_.back();
        auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
        if (it == cumulative_.end()) --it;
        i = static_cast<std::size_t>(it - cumulative_.begin());
      }
      if (bin_us_ <= 0) return to_us(values_us_[i]);
      return to_us(values_us_[i] + bin_us_ * random.uniform());
    }
  }
  return 0;
}

}  // namespace crazysim::rt
