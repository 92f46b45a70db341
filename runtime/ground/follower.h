// A ground-station follower: what flies one drone along a trajectory for one `follow`
// command (by mpc, by stream, by onboard). It sees the motion-capture poses the ground
// station receives and produces the CRTP packets a cflib script would send, per tick.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crtp.h"
#include "runtime/ground/trajectory.h"

namespace crazysim::rt {

class Follower {
 public:
  virtual ~Follower() = default;
  // A pose of this drone, captured at `t` (world frame, SI).
  virtual void add_pose(dsl::SimTime t, const Eigen::Vector3d& position_m,
                        const Eigen::Quaterniond& attitude) {}
  // A packet from this drone (downlink), for followers that wait on replies.
  virtual void receive(dsl::SimTime now, const fw::CrtpPacket& packet) {}
  // Called every tick: the packets to send now, oldest first.
  virtual std::vector<fw::CrtpPacket> tick(dsl::SimTime now) = 0;
  // Ends at the next tick (sending what hands control back, if anything).
  virtual void stop() = 0;
  virtual bool done() const = 0;
  // The reference at `now`, for tracking-error monitors.
  virtual TrajectoryPoint reference(dsl::SimTime now) const = 0;
};

}  // namespace crazysim::rt
