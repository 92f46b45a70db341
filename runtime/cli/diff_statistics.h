// The difference statistics of `crazysim firmware diff` (firmware_diff.cpp): two series of
// one variable sampled at the same times, compared sample by sample as they come (nothing
// is stored): the largest difference and when, the rms difference, and the first time the
// difference exceeds a tolerance (with both values then). Tested on made-up series in
// tests/runtime/cli/diff_statistics_test.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace crazysim::cli {

enum class DiffKind {
  Plain,    // |a - b|
  Angle,    // degrees: |a - b| wrapped into [0, 180] (yaw 179 against -179 differs by 2)
  BitField  // the number of bits that differ (a state word such as supervisor.info)
};

// The difference of one sample.
double sample_difference(DiffKind kind, double a, double b);

struct DiffStatistics {
  std::int64_t samples = 0;
  double max = 0;                         // the largest difference (0 with no sample)
  double max_at_s = 0;                    // its first time
  double rms = 0;                         // sqrt(mean(difference^2)); see finish()
  std::int64_t above = 0;                 // samples whose difference exceeds the tolerance
  std::optional<double> first_above_s;    // the first such time; none: always within
  double a_at_first = 0, b_at_first = 0;  // both values then
  std::int64_t nan_samples = 0;  // a sample where exactly one side is NaN (counts as above)
};

// Accumulates one variable's statistics sample by sample. A sample where both sides are
// NaN is equal; one NaN side is a difference of +infinity (above any tolerance).
class DiffAccumulator {
 public:
  DiffAccumulator(DiffKind kind = DiffKind::Plain, double tolerance = 0)
      : kind_(kind), tolerance_(tolerance) {}
  void add(double t_s, double a, double b);
  // The statistics so far (rms computed from the running sum).
  DiffStatistics result() const;
  bool within() const { return stats_.above == 0; }

 private:
  DiffKind kind_;
  double tolerance_;
  double sum_sq_ = 0;
  DiffStatistics stats_;
};

// The statistics of two whole series (same length as t_s), for tests and tools.
DiffStatistics diff_series(const std::vector<double>& t_s, const std::vector<double>& a,
                           const std::vector<double>& b, double tolerance,
                           DiffKind kind = DiffKind::Plain);

}  // namespace crazysim::cli
