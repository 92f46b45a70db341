// The high-level commander's planner (planner.c): takeoff, land and go_to as one
// 7th-order piece per axis; trajectories from memory; the state machine IDLE/FLYING/
// LANDING/DISABLED.
#pragma once

#include <cstdint>

#include "firmware/pptraj.h"
#include "firmware/pptraj_compressed.h"

namespace crazysim::fw {

enum class TrajectoryState : std::uint8_t { Idle = 0, Flying = 1, Landing = 3, Disabled = 4 };

class Planner {
 public:
  void init();
  void stop() { state_ = TrajectoryState::Idle; }
  void disable() { state_ = TrajectoryState::Disabled; }
  bool is_stopped() const { return state_ == TrajectoryState::Idle; }
  bool is_disabled() const { return state_ == TrajectoryState::Disabled; }
  TrajectoryState state() const { return state_; }
  bool is_finished(float t) const;

  // The goal at time t (s).
  TrajEval current_goal(float t) const;

  // Returns 0, or 1 when the planner refuses (the real codes).
  int takeoff(Vec3 curr_pos, float curr_yaw, float hover_height, float hover_yaw, float duration,
              float t);
  int land(Vec3 curr_pos, float curr_yaw, float hover_height, float hover_yaw, float duration,
           float t);
  int go_to_from(const TrajEval& curr, bool relative, bool linear, Vec3 hover_pos, float hover_yaw,
                 float duration, float t);
  int go_to(bool relative, bool linear, Vec3 hover_pos, float hover_yaw, float duration, float t);
  // A spiral arc from `curr` as one piece: `phi` rad (saturated at +-2 pi), radius r0 -> rf
  // (m, negative read as 0), climbing dz (m) over `duration` s, counter-clockwise unless
  // `clockwise`; forward along the heading, or `sideways`.
  int spiral_from(const TrajEval& curr, bool sideways, bool clockwise, float phi, float r0,
                  float rf, float dz, float duration, float t);
  // plan_start_trajectory: a trajectory of pieces owned by the caller (they must outlive the
  // flight), begun at t. `relative`: shifted so that it starts at `start_from`; with
  // `relative_yaw` too, turned about the world z axis by the shortest angle from its start
  // yaw to `start_yaw` (the shift is taken before the turn, as the real one does).
  int start_trajectory(const PiecewiseTraj& traj, bool reversed, bool relative, bool relative_yaw,
                       Vec3 start_from, float start_yaw, float t);
  // plan_start_compressed_trajectory: a loaded compressed trajectory, begun at t, shifted to
  // start at `start_from` if `relative`.
  int start_compressed_trajectory(const CompressedTraj& traj, bool relative, Vec3 start_from,
                                  float t);
  bool is_compressed() const { return type_ == Type::Compressed; }
  // The trajectory being flown.
  const PiecewiseTraj& trajectory() const { return uses_planned_ ? planned_ : external_; }

 private:
  int plan_vertical(Vec3 curr_pos, float curr_yaw, float height, float yaw, float duration, float t,
                    TrajectoryState next);
  enum class Type : std::uint8_t { Piecewise, Compressed };
  TrajectoryState state_ = TrajectoryState::Idle;
  Type type_ = Type::Piecewise;
  // Evaluating moves its playhead (a cache of the current piece), hence mutable.
  mutable CompressedTraj compressed_;
  bool reversed_ = false;
  bool uses_planned_ = true;
  // planner.c's `trajectory` is not NULL: a piecewise plan was started since init (a
  // compressed one sets only its own pointer). Without one, a plan is finished.
  bool has_trajectory_ = false;
  PiecewiseTraj planned_;
  Poly4d piece_;
  PiecewiseTraj external_;
};

}  // namespace crazysim::fw
