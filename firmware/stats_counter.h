// The firmware's rate counter (statsCnt.c, STATS_CNT_RATE_*): events are counted as they
// happen and turned into events per second over a window on the drone's millisecond clock.
// Behind every rate log (stabilizer.rtStab, estimator.rtApnd/rtRej, kalman.rtUpdate/rtPred/
// rtFinal) and crtp.rxRate/txRate (crtp.c's own counter follows the same rule). Header only;
// nothing allocates.
#pragma once

#include <cstdint>

namespace crazysim::fw {

class RateCounter {
 public:
  // A new rate is taken once more than `interval_ms` has passed since the last one. The
  // first window runs from time 0: more than `first_window_ms` (statsCnt.c: the interval;
  // crtp.c: 0, a rate at the first event after boot).
  explicit constexpr RateCounter(std::uint32_t interval_ms)
      : RateCounter(interval_ms, interval_ms) {}
  constexpr RateCounter(std::uint32_t interval_ms, std::uint32_t first_window_ms)
      : interval_ms_(interval_ms), window_ms_(first_window_ms) {}

  void event() { ++count_; }
  void events(std::uint32_t n) { count_ += n; }

  // At `now_ms`: when the window is over, the rate becomes the events since the last rate
  // divided by the time since it (events/s) and a new window starts. Returns whether it did.
  bool update(std::uint32_t now_ms) {
    const std::uint32_t dt_ms = now_ms - last_ms_;
    if (dt_ms <= window_ms_) return false;
    rate_ = 1000.0f * static_cast<float>(count_ - last_count_) / static_cast<float>(dt_ms);
    last_count_ = count_;
    last_ms_ = now_ms;
    window_ms_ = interval_ms_;
    return true;
  }

  // The latest rate, events per second (0 until the first window is over).
  float rate() const { return rate_; }
  // Where the latest rate is kept, for a log entry.
  const float* rate_ptr() const { return &rate_; }
  std::uint32_t count() const { return count_; }

 private:
  std::uint32_t interval_ms_;
  std::uint32_t window_ms_;
  std::uint32_t count_ = 0;
  std::uint32_t last_count_ = 0;
  std::uint32_t last_ms_ = 0;
  float rate_ = 0.0f;
};

}  // namespace crazysim::fw
