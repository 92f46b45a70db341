#include "firmware/planner.h"

#include <cmath>

namespace crazysim::fw {

namespace {
bool valid_duration(float d) { return std::isfinite(d) && d > 0.0f; }
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

void Planner::init() {
  state_ = TrajectoryState::Idle;
  reversed_ = false;
  uses_planned_ = true;
  planned_ = {};
  planned_.n_pieces = 1;
  planned_.pieces = &piece_;
  external_ = {};
}

bool Planner::is_finished(float t) const {
  return piecewise_is_finished(uses_planned_ ? planned_ : external_, t);
}

TrajEval Planner::current_goal(float t) const {
  const PiecewiseTraj& traj = uses_planned_ ? planned_ : external_;
  if (traj.pieces == nullptr) return {};
  return reversed_ ? piecewise_eval_reversed(traj, t) : piecewise_eval(traj, t);
}

int Planner::takeoff(Vec3 curr_pos, float curr_yaw, float hover_height, float hover_yaw,
                     float duration, float t) {
  if (state_ != TrajectoryState::Idle) return 1;
  if (!valid_duration(duration) || !finite(curr_pos) || !std::isfinite(hover_height) ||
      !std::isfinite(hover_yaw))
    return 1;
  Vec3 hover = curr_pos;
  hover.z = hover_height;
  const float goal_yaw = curr_yaw + wrap_pi(hover_yaw - curr_yaw);
  plan_7th_order_no_jerk(&piece_, duration, curr_pos, curr_yaw, {}, 0, {}, hover, goal_yaw, {}, 0,
                         {});
  planned_ = {};
  planned_.pieces = &piece_;
  planned_.n_pieces = 1;
  planned_.t_begin = t;
  uses_planned_ = true;
  reversed_ = false;
  state_ = TrajectoryState::Flying;
  return 0;
}

int Planner::land(Vec3 curr_pos, float curr_yaw, float hover_height, float hover_yaw,
                  float duration, float t) {
  if (state_ == TrajectoryState::Idle || state_ == TrajectoryState::Landing) return 1;
  if (!valid_duration(duration) || !finite(curr_pos) || !std::isfinite(hover_height) ||
      !std::isfinite(hover_yaw))
    return 1;
  Vec3 hover = curr_pos;
  hover.z = hover_height;
  const float goal_yaw = curr_yaw + wrap_pi(hover_yaw - curr_yaw);
  plan_7th_order_no_jerk(&piece_, duration, curr_pos, curr_yaw, {}, 0, {}, hover, goal_yaw, {}, 0,
                         {});
  planned_ = {};
  planned_.pieces = &piece_;
  planned_.n_pieces = 1;
  planned_.t_begin = t;
  uses_planned_ = true;
  reversed_ = false;
  state_ = TrajectoryState::Landing;
  return 0;
}

int Planner::go_to_from(const TrajEval& curr, bool relative, bool linear, Vec3 hover_pos,
                        float hover_yaw, float duration, float t) {
  if (!valid_duration(duration) || !finite(hover_pos) || !std::isfinite(hover_yaw)) return 1;
  if (relative) {
    hover_pos = hover_pos + curr.pos;
    hover_yaw += curr.yaw;
  }
  const float goal_yaw = curr.yaw + wrap_pi(hover_yaw - curr.yaw);
  if (linear) {
    // Same constant velocity at both ends: a straight line at even speed.
    const Vec3 vel = (1.0f / duration) * (hover_pos - curr.pos);
    const float dyaw = (goal_yaw - curr.yaw) / duration;
    plan_7th_order_no_jerk(&piece_, duration, curr.pos, curr.yaw, vel, dyaw, {}, hover_pos,
                           goal_yaw, vel, dyaw, {});
  } else {
    plan_7th_order_no_jerk(&piece_, duration, curr.pos, curr.yaw, curr.vel, curr.dyaw, curr.acc,
                           hover_pos, goal_yaw, {}, 0, {});
  }
  planned_ = {};
  planned_.pieces = &piece_;
  planned_.n_pieces = 1;
  planned_.t_begin = t;
  uses_planned_ = true;
  reversed_ = false;
  state_ = TrajectoryState::Flying;
  return 0;
}

int Planner::go_to(bool relative, bool linear, Vec3 hover_pos, float hover_yaw, float duration,
                   float t) {
  const TrajEval curr = current_goal(t);
  return go_to_from(curr, relative, linear, hover_pos, hover_yaw, duration, t);
}

int Planner::start_trajectory(const PiecewiseTraj& traj, bool reversed, float t) {
  if (traj.n_pieces == 0 || traj.pieces == nullptr || !(traj.timescale > 0)) return 1;
  external_ = traj;
  external_.t_begin = t;
  uses_planned_ = false;
  reversed_ = reversed;
  state_ = TrajectoryState::Flying;
  return 0;
}

}  // namespace crazysim::fw
