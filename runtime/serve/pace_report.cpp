#include "runtime/serve/pace_report.h"

#include <algorithm>

namespace crazysim::rt {

PaceReport::PaceReport(std::FILE* status, std::FILE* warnings, double speed)
    : status_(status), warnings_(warnings), speed_(speed), last_draw_(Clock::now()) {}

void PaceReport::tick(dsl::SimTime now, double lag_s, const UdpBridge& bridge) {
  const double sim_s = dsl::time_to_seconds(now);
  max_lag_s_ = std::max(max_lag_s_, lag_s);
  if (lag_s > kWarnLagS && lag_s >= 2 * warned_at_lag_s_) {
    if (drawn_) std::fputc('\n', status_);
    std::fprintf(warnings_,
                 "crazysim serve: %.3f s behind the wall clock at %.3f s simulated: this "
                 "machine does not fly the scenario at %gx (fewer drones, more -j or a lower "
                 "--speed keep the pace)\n",
                 lag_s, sim_s, speed_);
    std::fflush(warnings_);
    warned_at_lag_s_ = lag_s;
    ++warnings_given_;
  }
  if (status_ == nullptr) return;
  const Clock::time_point wall = Clock::now();
  const double dt = std::chrono::duration<double>(wall - last_draw_).count();
  if (dt < 1.0) return;
  const int n = bridge.drones();
  last_in_.resize(static_cast<std::size_t>(n), 0);
  last_out_.resize(static_cast<std::size_t>(n), 0);
  int clients = 0;
  std::uint64_t in = 0, out = 0;
  for (int k = 0; k < n; ++k) {
    const BridgeCounters& c = bridge.counters(k);
    const std::size_t i = static_cast<std::size_t>(k);
    if (c.received > last_in_[i]) ++clients;
    in += c.received - last_in_[i];
    out += c.sent - last_out_[i];
    last_in_[i] = c.received;
    last_out_[i] = c.sent;
  }
  std::fprintf(status_,
               "\r%8.1f s simulated | %.2fx real time | %.3f s behind (at most %.3f) | "
               "%d client%s | %.0f datagrams/s in, %.0f out  ",
               sim_s, (sim_s - last_sim_s_) / dt, lag_s, max_lag_s_, clients,
               clients == 1 ? "" : "s", static_cast<double>(in) / dt,
               static_cast<double>(out) / dt);
  std::fflush(status_);
  drawn_ = true;
  last_draw_ = wall;
  last_sim_s_ = sim_s;
}

void PaceReport::finish() {
  if (drawn_) std::fputc('\n', status_);
  drawn_ = false;
}

}  // namespace crazysim::rt
