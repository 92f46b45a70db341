// A one-line progress bar for `crazysim check` on a terminal: runs done, simulated time,
// real-time factor, redrawn in place.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>

namespace crazysim::cli {

// A one-line progress bar redrawn in place on a terminal (thread-safe).
class ProgressBar {
 public:
  ProgressBar(std::FILE* out, int runs, double total_sim_s);
  // Adds simulated seconds flown (by any run).
  void advance(double sim_s);
  void run_done();
  // Erases the bar so that a normal line can be printed; the next update redraws it.
  void clear();

 private:
  void draw_locked();
  std::FILE* out_;
  int runs_, done_ = 0;
  double total_sim_s_, sim_s_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
  std::mutex mutex_;
};

}  // namespace crazysim::cli
