#include "firmware/pptraj.h"

#include <cmath>

namespace crazysim::fw {

namespace {

// A polynomial (constant first) at t by Horner's rule, from a zero start (polyval).
float horner(const float* c, float t) {
  float x = 0.0f;
  for (int i = kPpCoeffs - 1; i >= 0; --i) x = x * t + c[i];
  return x;
}

// The derivative in place: c_{i-1} = i c_i (polyder).
void differentiate(float* c) {
  for (int i = 1; i < kPpCoeffs; ++i) c[i - 1] = static_cast<float>(i) * c[i];
  c[kPpCoeffs - 1] = 0.0f;
}

// One axis of a no-jerk 7th-order segment over T from (x0, dx0, ddx0, jerk 0) to (xf, dxf,
// ddxf, jerk 0): the closed-form coefficients, grouped as pptraj.c's poly7_nojerk groups
// them so that the floats come out the same. T <= 0 holds the end state.
void solve_axis(float* c, float T, float x0, float dx0, float ddx0, float xf, float dxf,
                float ddxf) {
  for (int i = 0; i < kPpCoeffs; ++i) c[i] = 0.0f;
  if (T <= 0.0f) {
    c[0] = xf;
    c[1] = dxf;
    c[2] = ddxf / 2;
    return;
  }
  float Tn[8];
  Tn[1] = T;
  for (int i = 2; i < 8; ++i) Tn[i] = Tn[i - 1] * T;
  const float T2 = Tn[2];
  c[0] = x0;
  c[1] = dx0;
  c[2] = ddx0 / 2;
  // The end conditions' weights per coefficient: x0 (and -xf), T dx0, T dxf, T^2 ddx0,
  // T^2 ddxf, then the sign and the divisor's factor of T^k.
  const float s4 = 14 * x0 - 14 * xf + 8 * T * dx0 + 6 * T * dxf + 2 * T2 * ddx0 - T2 * ddxf;
  const float s5 = 84 * x0 - 84 * xf + 45 * T * dx0 + 39 * T * dxf + 10 * T2 * ddx0 - 7 * T2 * ddxf;
  const float s6 =
      140 * x0 - 140 * xf + 72 * T * dx0 + 68 * T * dxf + 15 * T2 * ddx0 - 13 * T2 * ddxf;
  const float s7 = 10 * x0 - 10 * xf + 5 * T * dx0 + 5 * T * dxf + T2 * ddx0 - T2 * ddxf;
  c[4] = -(5 * s4) / (2 * Tn[4]);
  c[5] = s5 / Tn[5];
  c[6] = -s6 / (2 * Tn[6]);
  c[7] = (2 * s7) / Tn[7];
}

// polystretchtime: the coefficients of p(t / s), so that the piece lasts s times longer.
void stretch(Poly4d* piece, float s) {
  const float recip = 1.0f / s;
  for (auto& c : piece->p) {
    float scale = recip;
    for (int i = 1; i < kPpCoeffs; ++i) {
      c[i] *= scale;
      scale *= recip;
    }
  }
  piece->duration *= s;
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

// Not clamped to the piece (as pptraj.c: a reversed piece is evaluated at negative times).
TrajEval poly4d_eval(const Poly4d& piece, float t) {
  float c[4][kPpCoeffs];
  for (int a = 0; a < 4; ++a) {
    for (int i = 0; i < kPpCoeffs; ++i) c[a][i] = piece.p[a][i];
  }
  float d[4][4];  // [axis][derivative]
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 4; ++a) {
      d[a][k] = horner(c[a], t);
      differentiate(c[a]);
    }
  }
  TrajEval ev;
  ev.pos = {d[0][0], d[1][0], d[2][0]};
  ev.vel = {d[0][1], d[1][1], d[2][1]};
  ev.acc = {d[0][2], d[1][2], d[2][2]};
  ev.jerk = {d[0][3], d[1][3], d[2][3]};
  ev.yaw = d[3][0];
  ev.dyaw = d[3][1];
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
    // math3d's mrotz is Rodrigues' I + sin K + (1 - cos) K^2: its diagonal is
    // 1 - (1 - cos), which is not always cos in floats.
    const float c = 1.0f - (1.0f - std::cos(r)), s = std::sin(r);
    auto rot = [c, s](Vec3 v) { return Vec3{c * v.x - s * v.y, s * v.x + c * v.y, v.z}; };
    ev->pos = rot(ev->pos);
    ev->vel = rot(ev->vel);
    ev->acc = rot(ev->acc);
  }
  ev->yaw += r;
  ev->pos = ev->pos + shift;
}

TrajEval at_rest(TrajEval ev) {
  ev.vel = ev.acc = ev.jerk = ev.omega = Vec3{};
  ev.dyaw = 0;
  return ev;
}
}  // namespace

// The piece found by time since the start, stretched by the timescale and evaluated there
// (the derivatives come out per second of the stretched piece).
TrajEval piecewise_eval(const PiecewiseTraj& traj, float t) {
  if (traj.n_pieces == 0 || traj.pieces == nullptr || !(traj.timescale > 0)) return {};
  float local = t - traj.t_begin;
  for (int i = 0; i < traj.n_pieces; ++i) {
    const Poly4d& piece = traj.pieces[i];
    const float d = piece.duration * traj.timescale;
    if (local <= d) {
      Poly4d stretched = piece;
      stretch(&stretched, traj.timescale);
      TrajEval ev = poly4d_eval(stretched, local);
      transform(&ev, traj.shift, traj.shift_yaw);
      return ev;
    }
    local -= d;
  }
  const Poly4d& end = traj.pieces[traj.n_pieces - 1];
  TrajEval ev = poly4d_eval(end, end.duration);
  transform(&ev, traj.shift, traj.shift_yaw);
  return at_rest(ev);
}

// Backwards: the piece shifted in position only (the real one applies no yaw shift here),
// stretched, its odd coefficients negated (p(-t)) and evaluated at the time left to its
// end, negative.
TrajEval piecewise_eval_reversed(const PiecewiseTraj& traj, float t) {
  if (traj.n_pieces == 0 || traj.pieces == nullptr || !(traj.timescale > 0)) return {};
  float local = t - traj.t_begin;
  for (int i = traj.n_pieces - 1; i >= 0; --i) {
    const Poly4d& piece = traj.pieces[i];
    const float d = piece.duration * traj.timescale;
    if (local <= d) {
      Poly4d q = piece;
      q.p[0][0] += traj.shift.x;
      q.p[1][0] += traj.shift.y;
      q.p[2][0] += traj.shift.z;
      stretch(&q, traj.timescale);
      for (auto& c : q.p) {
        for (int k = 1; k < kPpCoeffs; k += 2) c[k] = -c[k];
      }
      return poly4d_eval(q, local - d);
    }
    local -= d;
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
