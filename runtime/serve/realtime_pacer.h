// Paces the lock-step loop to wall time for `crazysim serve`: simulated time runs at
// `speed` times wall time. When the simulation cannot keep up it runs flat out and the
// lag is reported; it never skips ticks (the simulation stays lock-stepped).
#pragma once

#include <chrono>

#include "dsl/scenario.h"

namespace crazysim::rt {

// The speeds a pacer keeps: slower is a stopped clock, faster is flat out. Within them every
// wall time it computes fits the clock (1e6 s, the longest scenario, at 0.001x is 31 years).
constexpr double kMinSpeed = 0.001;
constexpr double kMaxSpeed = 10000;

class RealtimePacer {
 public:
  // A speed outside kMinSpeed..kMaxSpeed is taken as the nearest bound (not a number: 1).
  explicit RealtimePacer(double speed);
  // Sleeps until the wall clock reaches simulated time `t`; returns at once when late.
  // The first call sets the clock: simulated time `t` is now.
  void wait_until(dsl::SimTime t);
  // Simulated seconds per wall second since the start.
  double real_time_factor(dsl::SimTime t) const;
  // How far behind the wall clock the simulation is at `t` (0 when on time), s.
  double lag_s(dsl::SimTime t) const;
  // The lag at `t`, kept if it is the largest so far (call it once a tick, after
  // wait_until); returns it.
  double observe(dsl::SimTime t);
  double max_lag_s() const { return max_lag_s_; }        // the largest observed, s
  double max_lag_at_s() const { return max_lag_at_s_; }  // its simulated time, s
  double speed() const { return speed_; }                // as kept

 private:
  using Clock = std::chrono::steady_clock;
  double speed_;
  Clock::time_point start_;
  bool started_ = false;
  double max_lag_s_ = 0, max_lag_at_s_ = 0;
};

}  // namespace crazysim::rt
