#include "runtime/cli/diff_statistics.h"

#include <bitset>
#include <cmath>
#include <limits>

namespace crazysim::cli {

double sample_difference(DiffKind kind, double a, double b) {
  const bool na = std::isnan(a), nb = std::isnan(b);
  if (na && nb) return 0;
  if (na || nb) return std::numeric_limits<double>::infinity();
  switch (kind) {
    case DiffKind::Angle: {
      double d = std::fmod(std::fabs(a - b), 360.0);
      return d > 180.0 ? 360.0 - d : d;
    }
    case DiffKind::BitField: {
      const auto x = static_cast<std::uint64_t>(static_cast<std::int64_t>(a)) ^
                     static_cast<std::uint64_t>(static_cast<std::int64_t>(b));
      return static_cast<double>(std::bitset<64>(x).count());
    }
    case DiffKind::Plain:
      break;
  }
  return std::fabs(a - b);
}

void DiffAccumulator::add(double t_s, double a, double b) {
  const double d = sample_difference(kind_, a, b);
  if (stats_.samples == 0 || d > stats_.max) {
    stats_.max = d;
    stats_.max_at_s = t_s;
  }
  ++stats_.samples;
  if (std::isinf(d)) {
    ++stats_.nan_samples;
  } else {
    sum_sq_ += d * d;
  }
  if (d > tolerance_) {
    if (stats_.above == 0) {
      stats_.first_above_s = t_s;
      stats_.a_at_first = a;
      stats_.b_at_first = b;
    }
    ++stats_.above;
  }
}

DiffStatistics DiffAccumulator::result() const {
  DiffStatistics s = stats_;
  const std::int64_t finite = s.samples - s.nan_samples;
  s.rms = finite > 0 ? std::sqrt(sum_sq_ / static_cast<double>(finite)) : 0;
  if (s.nan_samples > 0) s.rms = std::numeric_limits<double>::infinity();
  return s;
}

DiffStatistics diff_series(const std::vector<double>& t_s, const std::vector<double>& a,
                           const std::vector<double>& b, double tolerance, DiffKind kind) {
  DiffAccumulator acc(kind, tolerance);
  for (std::size_t k = 0; k < t_s.size() && k < a.size() && k < b.size(); ++k)
    acc.add(t_s[k], a[k], b[k]);
  return acc.result();
}

}  // namespace crazysim::cli
