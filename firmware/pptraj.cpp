#include "firmware/pptraj.h"

#include <cmath>

namespace crazysim::fw {

namespace {

// Value and the first three derivatives of a polynomial (constant first) at t.
void poly_eval(const float* c, float t, float* out /* [4] */) {
  float v = 0, d1 = 0, d2 = 0, d3 = 0;
  for (int i = kPpCoeffs - 1; i >= 0; --i) {
    d3 = d3 * t + d2;
    d2 = d2 * t + d1;
    d1 = d1 * t + v;
    v = v * t + c[i];
  }
  out[0] = v;
  out[1] = d1;
  out[2] = 2.0f * d2;
  out[3] = 6.0f * d3;
}

// Coefficients 4..7 of a no-jerk 7th-order segment (c0..c3 fixed by the start).
void solve_axis(float* c, float T, float p0, float v0, float a0, float p1, float v1, float a1) {
  c[0] = p0;
  c[1] = v0;
  c[2] = a0 / 2.0f;
  c[3] = 0.0f;
  // Scaled unknowns d_k = c_k T^k solve a constant 4x4 system (end p, v, a, jerk 0).
  const float P = p1 - p0 - v0 * T - a0 * T * T / 2.0f;
  const float V = (v1 - v0 - a0 * T) * T;
  const float A = (a1 - a0) * T * T;
  const float d4 = 35.0f * P - 15.0f * V + 2.5f * A;
  const float d5 = -84.0f * P + 39.0f * V - 7.0f * A;
  const float d6 = 70.0f * P - 34.0f * V + 6.5f * A;
  const float d7 = -20.0f * P + 10.0f * V - 2.0f * A;
  const float T2 = T * T, T4 = T2 * T2;
  c[4] = d4 / T4;
  c[5] = d5 / (T4 * T);
  c[6] = d6 / (T4 * T2);
  c[7] = d7 / (T4 * T2 * T);
}

}  // namespace

Vec3 flatness_omega(Vec3 acc, Vec3 jerk, float yaw, float dyaw) {
  const Vec3 thrust = acc + Vec3{0, 0, kGravity};
  const float thrust_mag = norm(thrust);
  if (thrust_mag < 1e-6f) return {};
  const Vec3 z_body = (1.0f / thrust_mag) * thrust;
  const Vec3 x_world{std::cos(yaw), std::sin(yaw), 0};
  const Vec3 y_body = normalized(cross(z_body, x_world));
  const Vec3 x_body = cross(y_body, z_body);
  const Vec3 jerk_orth = jerk - dot(jerk, z_body) * z_body;
  const Vec3 h_w = (1.0f / thrust_mag) * jerk_orth;
  return {-dot(h_w, y_body), dot(h_w, x_body), z_body.z * dyaw};
}

TrajEval poly4d_eval(const Poly4d& piece, float t) {
  if (t < 0) t = 0;
  if (t > piece.duration) t = piece.duration;
  float ax[4][4];
  for (int a = 0; a < 4; ++a) poly_eval(piece.p[a], t, ax[a]);
  TrajEval ev;
  ev.pos = {ax[0][0], ax[1][0], ax[2][0]};
  ev.vel = {ax[0][1], ax[1][1], ax[2][1]};
  ev.acc = {ax[0][2], ax[1][2], ax[2][2]};
  ev.jerk = {ax[0][3], ax[1][3], ax[2][3]};
  ev.yaw = ax[3][0];
  ev.dyaw = ax[3][1];
  ev.omega = flatness_omega(ev.acc, ev.jerk, ev.yaw, ev.dyaw);
  return ev;
}

float piecewise_duration(const PiecewiseTraj& traj) {
  float d = 0;
  for (int i = 0; i < traj.n_pieces; ++i) d += traj.pieces[i].duration;
  return d * traj.timescale;
}

bool piecewise_is_finished(const PiecewiseTraj& traj, float t) {
  return (t - traj.t_begin) >= piecewise_duration(traj);
}

namespace {
// traj_eval_transform: position, velocity and acceleration turned about the world z axis
// by the (wrapped) yaw shift, the yaw shifted, then the position shifted. The jerk and the
// body rates stay as evaluated (the real one leaves them so).
void transform(TrajEval* ev, Vec3 shift, float rotation) {
  const float r = normalize_radians(rotation);
  if (r != 0.0f) {
    const float c = std::cos(r), s = std::sin(r);
    auto rot = [c, s](Vec3 v) { return Vec3{c * v.x - s * v.y, s * v.x + c * v.y, v.z}; };
    ev->pos = rot(ev->pos);
    ev->vel = rot(ev->vel);
    ev->acc = rot(ev->acc);
  }
  ev->yaw += r;
  ev->pos = ev->pos + shift;
}

// Scales the derivatives of an evaluation by 1/timescale (sign -1: run backwards).
TrajEval scale_time(TrajEval ev, const PiecewiseTraj& traj, float sign) {
  const float s = sign / traj.timescale;
  ev.vel = s * ev.vel;
  ev.acc = (s * s) * ev.acc;
  ev.jerk = (s * s * s) * ev.jerk;
  ev.dyaw *= s;
  ev.omega = flatness_omega(ev.acc, ev.jerk, ev.yaw, ev.dyaw);
  return ev;
}

TrajEval at_rest(TrajEval ev) {
  ev.vel = ev.acc = ev.jerk = ev.omega = Vec3{};
  ev.dyaw = 0;
  return ev;
}
}  // namespace

TrajEval piecewise_eval(const PiecewiseTraj& traj, float t) {
  if (traj.n_pieces == 0 || traj.pieces == nullptr || !(traj.timescale > 0)) return {};
  float local = (t - traj.t_begin) / traj.timescale;
  if (local < 0) local = 0;
  for (int i = 0; i < traj.n_pieces; ++i) {
    const Poly4d& piece = traj.pieces[i];
    if (local <= piece.duration) {
      TrajEval ev = scale_time(poly4d_eval(piece, local), traj, 1.0f);
      transform(&ev, traj.shift, traj.shift_yaw);
      return ev;
    }
    local -= piece.duration;
  }
  const Poly4d& end = traj.pieces[traj.n_pieces - 1];
  TrajEval ev = poly4d_eval(end, end.duration);
  transform(&ev, traj.shift, traj.shift_yaw);
  return at_rest(ev);
}

// Backwards: shifted in position only (the real one applies no yaw shift here).
TrajEval piecewise_eval_reversed(const PiecewiseTraj& traj, float t) {
  if (traj.n_pieces == 0 || traj.pieces == nullptr || !(traj.timescale > 0)) return {};
  float local = (t - traj.t_begin) / traj.timescale;
  if (local < 0) local = 0;
  for (int i = traj.n_pieces - 1; i >= 0; --i) {
    const Poly4d& piece = traj.pieces[i];
    if (local <= piece.duration) {
      TrajEval ev = scale_time(poly4d_eval(piece, piece.duration - local), traj, -1.0f);
      ev.pos = ev.pos + traj.shift;
      return ev;
    }
    local -= piece.duration;
  }
  TrajEval ev = poly4d_eval(traj.pieces[0], 0.0f);
  ev.pos = ev.pos + traj.shift;
  return at_rest(ev);
}

void plan_7th_order_no_jerk(Poly4d* piece, float duration, Vec3 p0, float y0, Vec3 v0, float dy0,
                            Vec3 a0, Vec3 p1, float y1, Vec3 v1, float dy1, Vec3 a1) {
  piece->duration = duration;
  solve_axis(piece->p[0], duration, p0.x, v0.x, a0.x, p1.x, v1.x, a1.x);
  solve_axis(piece->p[1], duration, p0.y, v0.y, a0.y, p1.y, v1.y, a1.y);
  solve_axis(piece->p[2], duration, p0.z, v0.z, a0.z, p1.z, v1.z, a1.z);
  solve_axis(piece->p[3], duration, y0, dy0, 0.0f, y1, dy1, 0.0f);
}

}  // namespace crazysim::fw
