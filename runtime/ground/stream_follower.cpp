#include "runtime/ground/stream_follower.h"

#include <algorithm>
#include <cmath>

#include "runtime/client/packets.h"

namespace crazysim::rt {

StreamFollower::StreamFollower(std::shared_ptr<const Trajectory> trajectory, double rate_hz,
                               dsl::SimTime start, dsl::SimTime end)
    : trajectory_(std::move(trajectory)),
      start_(start),
      end_(end),
      period_us_(std::max<dsl::SimTime>(1, std::llround(1e6 / rate_hz))),
      next_(start) {}

TrajectoryPoint StreamFollower::reference(dsl::SimTime now) const {
  return trajectory_->at(dsl::time_to_seconds(now - start_));
}

std::vector<fw::CrtpPacket> StreamFollower::tick(dsl::SimTime now) {
  std::vector<fw::CrtpPacket> out;
  if (done_) return out;
  if (stop_requested_ || (end_ > 0 && now >= end_)) {
    done_ = true;
    if (sent_) out.push_back(client::packets::notify_setpoints_stop());
    return out;
  }
  if (now < next_) return out;
  while (next_ <= now) next_ += period_us_;
  const TrajectoryPoint p = reference(now);
  out.push_back(client::packets::setpoint_position(p.position_m.x(), p.position_m.y(),
                                                   p.position_m.z(), p.yaw_rad * 180 / M_PI));
  sent_ = true;
  return out;
}

}  // namespace crazysim::rt
