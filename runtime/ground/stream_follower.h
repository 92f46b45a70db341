// `follow(trajectory, by: stream(rate))`: the ground station streams position setpoints
// (generic setpoint type 7: x, y, z, yaw deg), as cflib's send_position_setpoint does, at
// the given rate on integer sim time; at the end, notifySetpointsStop.
#pragma once

#include <memory>

#include "runtime/ground/follower.h"

namespace crazysim::rt {

class StreamFollower : public Follower {
 public:
  StreamFollower(std::shared_ptr<const Trajectory> trajectory, double rate_hz, dsl::SimTime start,
                 dsl::SimTime end);

  std::vector<fw::CrtpPacket> tick(dsl::SimTime now) override;
  void stop() override { stop_requested_ = true; }
  bool done() const override { return done_; }
  TrajectoryPoint reference(dsl::SimTime now) const override;

 private:
  std::shared_ptr<const Trajectory> trajectory_;
  dsl::SimTime start_, end_, period_us_, next_;
  bool sent_ = false, done_ = false, stop_requested_ = false;
};

}  // namespace crazysim::rt
