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
  const float goal_yaw = curr_yaw + wrap_pi(yaw - curr_yaw);
  plan_7th_order_no_jerk(&piece_, duration, curr_pos, curr_yaw, {}, 0, {}, hover, goal_yaw, {}, 0,
                         {});
  planned_ = {};
  planned_.pieces = &piece_;
  planned_.n_pieces = 1;
  planned_.t_begin = t;
  uses_planned_ = true;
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

int Planner::spiral_from(const TrajEval& curr, bool sideways, bool clockwise, float phi, float r0,
                         float rf, float dz, float duration, float t) {
  if (!valid_duration(duration) || !std::isfinite(phi) || !(r0 > 0) || !(rf > 0) ||
      !std::isfinite(r0) || !std::isfinite(rf) || !std::isfinite(dz) ||
      std::fabs(phi) > 2.0f * kPi + 1e-6f)
    return 1;
  const float dir = clockwise ? -1.0f : 1.0f;
  // Forward: the tangent is the heading; sideways: the heading points away from the centre.
  const float tangent0 = sideways ? curr.yaw + dir * kPi / 2.0f : curr.yaw;
  const float to_center = tangent0 + dir * kPi / 2.0f;
  const Vec3 center{curr.pos.x + r0 * std::cos(to_center), curr.pos.y + r0 * std::sin(to_center),
                    curr.pos.z};
  const float alpha0 = to_center + kPi;  // angle of the drone seen from the centre
  const float yaw_offset = curr.yaw - tangent0;
  const int n = std::max(
      1, std::min(kMaxPlannedPieces, static_cast<int>(std::ceil(std::fabs(phi) / (kPi / 4.0f)))));
  const float seg = duration / static_cast<float>(n);
  const float w = dir * std::fabs(phi) / duration;  // rad/s about +z
  const float dr = (rf - r0) / duration;
  const float vz = dz / duration;
  auto at = [&](float tau, Vec3* p, Vec3* v, Vec3* a, float* yaw) {
    const float r = r0 + dr * tau;
    const float ang = alpha0 + w * tau;
    const float c = std::cos(ang), s = std::sin(ang);
    *p = {center.x + r * c, center.y + r * s, curr.pos.z + vz * tau};
    *v = {dr * c - r * w * s, dr * s + r * w * c, vz};
    *a = {-2.0f * dr * w * s - r * w * w * c, 2.0f * dr * w * c - r * w * w * s, 0.0f};
    *yaw = ang + dir * kPi / 2.0f + yaw_offset;
  };
  for (int i = 0; i < n; ++i) {
    Vec3 p0, v0, a0, p1, v1, a1;
    float y0, y1;
    at(seg * static_cast<float>(i), &p0, &v0, &a0, &y0);
    at(seg * static_cast<float>(i + 1), &p1, &v1, &a1, &y1);
    if (i == 0) {
      p0 = curr.pos;  // start exactly at the current goal
      y0 = curr.yaw;
    }
    y1 = y0 + w * seg;
    plan_7th_order_no_jerk(&spiral_[i], seg, p0, y0, v0, w, a0, p1, y1, v1, w, a1);
  }
  planned_ = {};
  planned_.pieces = spiral_;
  planned_.n_pieces = static_cast<std::uint8_t>(n);
  planned_.t_begin = t;
  uses_planned_ = true;
  reversed_ = false;
  state_ = TrajectoryState::Flying;
  return 0;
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
