#include "firmware/planner.h"

#include <algorithm>
#include <cmath>

namespace crazysim::fw {

namespace {
bool valid_duration(float d) { return std::isfinite(d) && d > 0.0f; }
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

void Planner::init() {
  state_ = TrajectoryState::Idle;
  reversed_ = false;
  has_trajectory_ = false;
  uses_planned_ = true;
  type_ = Type::Piecewise;
  planned_ = {};
  planned_.n_pieces = 1;
  planned_.pieces = &piece_;
  external_ = {};
}

bool Planner::is_finished(float t) const {
  if (!has_trajectory_) return true;  // plan_is_finished: no trajectory yet
  if (type_ == Type::Compressed) return compressed_is_finished(compressed_, t);
  return piecewise_is_finished(uses_planned_ ? planned_ : external_, t);
}

TrajEval Planner::current_goal(float t) const {
  if (type_ == Type::Compressed) return compressed_eval(&compressed_, t);
  const PiecewiseTraj& traj = uses_planned_ ? planned_ : external_;
  if (traj.pieces == nullptr) return {};
  return reversed_ ? piecewise_eval_reversed(traj, t) : piecewise_eval(traj, t);
}

int Planner::takeoff(Vec3 curr_pos, float curr_yaw, float hover_height, float hover_yaw,
                     float duration, float t) {
  if (state_ != TrajectoryState::Idle) return 1;
  return plan_vertical(curr_pos, curr_yaw, hover_height, hover_yaw, duration, t,
                       TrajectoryState::Flying);
}

int Planner::land(Vec3 curr_pos, float curr_yaw, float hover_height, float hover_yaw,
                  float duration, float t) {
  // From any state but Landing: also from Idle, after a setpoint stream handed the drone
  // back with notifySetpointsStop (the spec's hand-over), so that a script's land is obeyed.
  if (state_ == TrajectoryState::Landing) return 1;
  return plan_vertical(curr_pos, curr_yaw, hover_height, hover_yaw, duration, t,
                       TrajectoryState::Landing);
}

// Takeoff and land: one no-jerk 7th-order piece straight up or down to the height, turning
// the short way to the yaw, from rest to rest.
int Planner::plan_vertical(Vec3 curr_pos, float curr_yaw, float height, float yaw, float duration,
                           float t, TrajectoryState next) {
  if (!valid_duration(duration) || !finite(curr_pos) || !std::isfinite(height) ||
      !std::isfinite(yaw))
    return 1;
  Vec3 hover = curr_pos;
  hover.z = height;
  // Both yaws normalised first; the piece starts at the normalised one (plan_takeoff_or_landing).
  yaw = normalize_radians(yaw);
  curr_yaw = normalize_radians(curr_yaw);
  const float goal_yaw = curr_yaw + shortest_signed_angle_radians(curr_yaw, yaw);
  plan_7th_order_no_jerk(&piece_, duration, curr_pos, curr_yaw, {}, 0, {}, hover, goal_yaw, {}, 0,
                         {});
  planned_ = {};
  planned_.pieces = &piece_;
  planned_.n_pieces = 1;
  planned_.t_begin = t;
  uses_planned_ = true;
  has_trajectory_ = true;
  type_ = Type::Piecewise;
  reversed_ = false;
  state_ = next;
  return 0;
}

int Planner::go_to_from(const TrajEval& curr, bool relative, bool linear, Vec3 hover_pos,
                        float hover_yaw, float duration, float t) {
  if (!valid_duration(duration) || !finite(hover_pos) || !std::isfinite(hover_yaw)) return 1;
  if (relative) {
    hover_pos = hover_pos + curr.pos;
    hover_yaw += curr.yaw;
  }
  // The shortest turn between the normalised yaws, from the normalised current one.
  const float curr_yaw = normalize_radians(curr.yaw);
  hover_yaw = normalize_radians(hover_yaw);
  const float delta_yaw = shortest_signed_angle_radians(curr_yaw, hover_yaw);
  const float goal_yaw = curr_yaw + delta_yaw;
  if (linear) {
    // Same constant velocity at both ends: a straight line at even speed.
    const Vec3 vel = (1.0f / duration) * (hover_pos - curr.pos);
    const float omz = delta_yaw / duration;
    plan_7th_order_no_jerk(&piece_, duration, curr.pos, curr_yaw, vel, omz, {}, hover_pos, goal_yaw,
                           vel, omz, {});
  } else {
    // From the goal's body yaw rate omega.z (z_body.z * dyaw), as plan_go_to_from: on a
    // tilted goal less than the yaw's own rate.
    plan_7th_order_no_jerk(&piece_, duration, curr.pos, curr_yaw, curr.vel, curr.omega.z, curr.acc,
                           hover_pos, goal_yaw, {}, 0, {});
  }
  planned_ = {};
  planned_.pieces = &piece_;
  planned_.n_pieces = 1;
  planned_.t_begin = t;
  uses_planned_ = true;
  has_trajectory_ = true;
  type_ = Type::Piecewise;
  reversed_ = false;
  state_ = TrajectoryState::Flying;
  return 0;
}

int Planner::go_to(bool relative, bool linear, Vec3 hover_pos, float hover_yaw, float duration,
                   float t) {
  const TrajEval curr = current_goal(t);
  return go_to_from(curr, relative, linear, hover_pos, hover_yaw, duration, t);
}

// plan_spiral_from: one 7th-order piece over the whole duration from the spiral's state at
// the start (position, velocity, acceleration, yaw rate) to its state at the end; the
// angle saturates at +-2 pi and negative radii at 0. Forward, the heading is the tangent;
// sideways, the heading points at the centre's far side (the centre is on the drone's left
// or right, depending on the sense).
int Planner::spiral_from(const TrajEval& curr, bool sideways, bool clockwise, float phi, float r0,
                         float rf, float dz, float duration, float t) {
  if (phi > 2.0f * kPi) phi = 2.0f * kPi;
  if (phi < -2.0f * kPi) phi = -2.0f * kPi;
  if (r0 < 0) r0 = 0;
  if (rf < 0) rf = 0;
  const float sense = clockwise ? 1.0f : -1.0f;
  const float omz = -sense * phi / duration;
  const float vz = dz / duration;
  const float dr = (rf - r0) / duration;
  const Vec3 p0 = curr.pos;
  const float yaw0 = wrap_pi(curr.yaw);
  const float yaw1 = yaw0 - sense * phi;
  const float c0 = std::cos(yaw0), s0 = std::sin(yaw0);
  const float c1 = std::cos(yaw1), s1 = std::sin(yaw1);
  const float w2 = omz * omz;
  Vec3 centre, v0, a0, rel1, v1, a1;
  if (sideways) {
    centre = {p0.x + sense * r0 * c0, p0.y + sense * r0 * s0, p0.z};
    v0 = {sense * (r0 * s0 * omz - dr * c0), sense * (-r0 * c0 * omz - dr * s0), vz};
    a0 = {sense * (r0 * c0 * w2 + 2 * dr * s0 * omz), sense * (r0 * s0 * w2 - 2 * dr * c0 * omz),
          0};
    rel1 = {-sense * rf * c1, -sense * rf * s1, 0};
    v1 = {sense * (rf * s1 * omz - dr * c1), sense * (-rf * c1 * omz - dr * s1), vz};
    a1 = {sense * (rf * c1 * w2 + 2 * dr * s1 * omz), sense * (rf * s1 * w2 - 2 * dr * c1 * omz),
          0};
  } else {
    centre = {p0.x + sense * r0 * s0, p0.y - sense * r0 * c0, p0.z};
    v0 = {-sense * (r0 * c0 * omz + dr * s0), sense * (-r0 * s0 * omz + dr * c0), vz};
    a0 = {sense * (r0 * s0 * w2 - 2 * dr * c0 * omz), sense * (-r0 * c0 * w2 - 2 * dr * s0 * omz),
          0};
    rel1 = {-sense * rf * s1, sense * rf * c1, 0};
    v1 = {-sense * (rf * c1 * omz + dr * s1), sense * (-rf * s1 * omz + dr * c1), vz};
    a1 = {sense * (rf * s1 * w2 - 2 * dr * c1 * omz), sense * (-rf * c1 * w2 - 2 * dr * s1 * omz),
          0};
  }
  const Vec3 p1{centre.x + rel1.x, centre.y + rel1.y, p0.z + dz};
  plan_7th_order_no_jerk(&piece_, duration, p0, yaw0, v0, omz, a0, p1, yaw1, v1, omz, a1);
  planned_ = {};
  planned_.pieces = &piece_;
  planned_.n_pieces = 1;
  planned_.t_begin = t;
  uses_planned_ = true;
  has_trajectory_ = true;
  type_ = Type::Piecewise;
  reversed_ = false;
  state_ = TrajectoryState::Flying;
  return 0;
}

int Planner::start_trajectory(const PiecewiseTraj& traj, bool reversed, bool relative,
                              bool relative_yaw, Vec3 start_from, float start_yaw, float t) {
  if (traj.n_pieces == 0 || traj.pieces == nullptr || !(traj.timescale > 0)) return 1;
  external_ = traj;
  external_.t_begin = t;
  external_.shift = {};
  external_.shift_yaw = 0;
  if (relative) {
    const TrajEval init =
        reversed ? piecewise_eval_reversed(external_, t) : piecewise_eval(external_, t);
    external_.shift = start_from - init.pos;
    if (relative_yaw) external_.shift_yaw = wrap_pi(wrap_pi(start_yaw) - wrap_pi(init.yaw));
  }
  uses_planned_ = false;
  has_trajectory_ = true;
  type_ = Type::Piecewise;
  reversed_ = reversed;
  state_ = TrajectoryState::Flying;
  return 0;
}

int Planner::start_compressed_trajectory(const CompressedTraj& traj, bool relative, Vec3 start_from,
                                         float t) {
  compressed_ = traj;
  compressed_.t_begin = t;
  compressed_.shift = {};
  if (relative) {
    const TrajEval init = compressed_eval(&compressed_, t);
    compressed_.shift = start_from - init.pos;
  }
  type_ = Type::Compressed;
  reversed_ = false;
  state_ = TrajectoryState::Flying;
  return 0;
}

}  // namespace crazysim::fw
