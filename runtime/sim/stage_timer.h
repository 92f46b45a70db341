// Wall time of the tick's stages, for `crazysim bench` (RunOptions::profile_stages): a
// scoped timer adds the time of its scope to a total. Off, it reads no clock: one branch
// when it is made and one when it ends.
#pragma once

#include <chrono>

namespace crazysim::rt {

using StageClock = std::chrono::steady_clock;

inline double seconds_since(StageClock::time_point t0) {
  return std::chrono::duration<double>(StageClock::now() - t0).count();
}

class StageTimer {
 public:
  StageTimer(bool on, double& total_s)
      : total_s_(on ? &total_s : nullptr),
        start_(on ? StageClock::now() : StageClock::time_point{}) {}
  ~StageTimer() {
    if (total_s_) *total_s_ += seconds_since(start_);
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double* total_s_;
  StageClock::time_point start_;
};

}  // namespace crazysim::rt
