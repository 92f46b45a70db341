// `follow(trajectory, by: onboard)`: the ground station does what a cflib script does with
// the high-level commander: it finds the trajectory memory (memory port 4: count, then the
// details of each), writes the poly4d pieces into it one write at a time (each waits for
// its acknowledgement and is resent after 100 ms without one), DEFINE_TRAJECTORY, and on
// its reply START_TRAJECTORY (absolute positions). The upload happens at the follow's time,
// so the trajectory starts once it is defined (a few hundred ms later over a 2 ms radio);
// the reference starts there too. Shapes that are not polynomials are sampled into
// 7th-order pieces (at most 31: the 4096-byte memory holds 31 pieces of 132 bytes).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/ground/follower.h"

namespace crazysim::rt {

class OnboardFollower : public Follower {
 public:
  // `pieces` cover the flight (see pieces_for_onboard); `trajectory_id` names the
  // DEFINE/START pair; the pieces go to `memory_offset` bytes into the trajectory memory.
  OnboardFollower(std::shared_ptr<const Trajectory> trajectory, std::vector<PolyPiece> pieces,
                  std::uint8_t trajectory_id, std::uint32_t memory_offset, dsl::SimTime now);

  void receive(dsl::SimTime now, const fw::CrtpPacket& packet) override;
  std::vector<fw::CrtpPacket> tick(dsl::SimTime now) override;
  // The onboard trajectory runs on; stopping only forgets the reference (the next
  // high-level command takes over, as on a real Crazyflie).
  void stop() override { done_ = true; }
  bool done() const override { return done_; }
  TrajectoryPoint reference(dsl::SimTime now) const override;

  bool started() const { return phase_ == Phase::Running && start_ >= 0; }
  bool failed() const { return failed_; }  // no trajectory memory, or a refused write/define
  dsl::SimTime start_time() const { return start_; }

 private:
  enum class Phase { Count, Details, Write, Define, Running };
  fw::CrtpPacket request() const;  // the request of the current step

  std::shared_ptr<const Trajectory> trajectory_;
  std::vector<std::uint8_t> bytes_;  // the pieces as the firmware lays them out
  std::uint8_t trajectory_id_;
  std::uint32_t memory_offset_;
  int pieces_;
  double total_s_ = 0;  // duration of all pieces
  Phase phase_ = Phase::Count;
  int memory_count_ = 0, memory_probe_ = 0, memory_id_ = -1;
  std::size_t written_ = 0;   // bytes acknowledged
  bool answered_ = true;      // the last request got its reply
  dsl::SimTime sent_at_ = 0;  // when the last request went out
  dsl::SimTime start_ = 0;
  bool done_ = false, failed_ = false;
};

// The pieces an onboard follow of `traj` uploads for a flight of `duration_s` (the
// polynomial's own pieces, or a sampling of other shapes into at most 31 pieces).
std::vector<PolyPiece> pieces_for_onboard(const Trajectory& traj, double duration_s);

}  // namespace crazysim::rt
