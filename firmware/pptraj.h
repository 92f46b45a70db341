// Polynomial trajectory pieces (pptraj.c): 4-D (x, y, z, yaw) 7th-order pieces,
// evaluated with derivatives; body rates from differential flatness.
#pragma once

#include <cstdint>

#include "firmware/math_util.h"

namespace crazysim::fw {

constexpr int kPpCoeffs = 8;

// One piece: coefficients constant first, per axis x, y, z (m) and yaw (rad).
struct Poly4d {
  float p[4][kPpCoeffs] = {};
  float duration = 0;  // s
};

struct TrajEval {
  Vec3 pos, vel, acc, jerk;  // m, m/s, m/s^2, m/s^3
  float yaw = 0;             // rad
  float dyaw = 0;            // rad/s
  Vec3 omega;                // rad/s, body rates by differential flatness
};

// A sequence of pieces started at t_begin, scaled in time and shifted in space.
struct PiecewiseTraj {
  float t_begin = 0;    // s
  float timescale = 1;  // >1 = slower
  Vec3 shift;           // m
  float shift_yaw = 0;  // rad
  std::uint8_t n_pieces = 0;
  const Poly4d* pieces = nullptr;
};

// Evaluates a piece at local time t (s, clamped to 0..duration).
TrajEval poly4d_eval(const Poly4d& piece, float t);
// Evaluates a trajectory at absolute time t; after the end it holds the end pose at rest.
TrajEval piecewise_eval(const PiecewiseTraj& traj, float t);
// As piecewise_eval, run backwards from the end.
TrajEval piecewise_eval_reversed(const PiecewiseTraj& traj, float t);
// Total duration (s) including the timescale.
float piecewise_duration(const PiecewiseTraj& traj);
// True once t is past the end.
bool piecewise_is_finished(const PiecewiseTraj& traj, float t);

// One 7th-order piece per axis from (p0, v0, a0, jerk 0) to (p1, v1, a1, jerk 0)
// over `duration` s; yaw likewise from (y0, dy0, 0) to (y1, dy1, 0).
void plan_7th_order_no_jerk(Poly4d* piece, float duration, Vec3 p0, float y0, Vec3 v0, float dy0,
                            Vec3 a0, Vec3 p1, float y1, Vec3 v1, float dy1, Vec3 a1);

// Body rates of a flat output (acc, jerk, yaw, dyaw).
Vec3 flatness_omega(Vec3 acc, Vec3 jerk, float yaw, float dyaw);

}  // namespace crazysim::fw
