// What `crazysim serve` says about its pace while it flies (docs/clients.md, "Pace"): a
// warning on stderr when the simulation falls more than kWarnLagS behind the wall clock
// (and again each time the lag doubles), and, when given a terminal, a status line redrawn
// once a wall second: simulated time, the real-time factor over that second, the lag now
// and at most, the clients heard from in that second, the datagrams per second in and out.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/serve/udp_bridge.h"

namespace crazysim::rt {

class PaceReport {
 public:
  static constexpr double kWarnLagS = 0.05;
  // `status`: the terminal for the status line, or null for none; `warnings`: where the
  // lag warnings go. `speed` as the pacer keeps it.
  PaceReport(std::FILE* status, std::FILE* warnings, double speed);
  // After each tick's wait: the simulated time and the pacer's lag then, s.
  void tick(dsl::SimTime now, double lag_s, const UdpBridge& bridge);
  // Ends the status line (a newline), if one was drawn.
  void finish();
  int warnings_given() const { return warnings_given_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::FILE* status_;
  std::FILE* warnings_;
  double speed_;
  double max_lag_s_ = 0;
  double warned_at_lag_s_ = 0;  // the lag of the last warning (0: none yet)
  int warnings_given_ = 0;
  bool drawn_ = false;
  Clock::time_point last_draw_;
  double last_sim_s_ = 0;
  std::vector<std::uint64_t> last_in_, last_out_;
};

}  // namespace crazysim::rt
