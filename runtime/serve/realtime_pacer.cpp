#include "runtime/serve/realtime_pacer.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace crazysim::rt {

RealtimePacer::RealtimePacer(double speed)
    : speed_(std::isnan(speed) ? 1 : std::clamp(speed, kMinSpeed, kMaxSpeed)),
      start_(Clock::now()) {}

void RealtimePacer::wait_until(dsl::SimTime t) {
  if (!started_) {
    // Setting up the simulation takes a while: its first tick, not construction, is t.
    start_ = Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(dsl::time_to_seconds(t) / speed_));
    started_ = true;
  }
  const auto due = start_ + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(dsl::time_to_seconds(t) / speed_));
  if (Clock::now() < due) std::this_thread::sleep_until(due);
}

double RealtimePacer::real_time_factor(dsl::SimTime t) const {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  return wall > 0 ? dsl::time_to_seconds(t) / wall : 0;
}

double RealtimePacer::lag_s(dsl::SimTime t) const {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  return std::max(0.0, wall - dsl::time_to_seconds(t) / speed_);
}

double RealtimePacer::observe(dsl::SimTime t) {
  const double lag = lag_s(t);
  if (lag > max_lag_s_) {
    max_lag_s_ = lag;
    max_lag_at_s_ = dsl::time_to_seconds(t);
  }
  return lag;
}

}  // namespace crazysim::rt
