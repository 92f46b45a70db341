#include "firmware/pptraj_compressed.h"

#include "firmware/math_util.h"

namespace crazysim::fw {

namespace {

constexpr float kDurationScale = 1000.0f;        // stored in ms
constexpr float kDistanceScale = 1000.0f;        // stored in mm
constexpr float kAngleScale = 1800.0f / kPi;     // stored in 1/10 degree
constexpr int kControlPoints[4] = {0, 1, 3, 7};  // stored per coordinate, by type
constexpr float kFactorial[kPpCoeffs] = {1, 1, 2, 6, 24, 120, 720, 5040};

struct Reader {
  const std::uint8_t* mem;
  std::uint32_t size;
  std::uint8_t byte(std::int64_t at) const {
    return at >= 0 && at < static_cast<std::int64_t>(size) ? mem[at] : 0;
  }
  std::uint16_t u16(std::int64_t at) const {
    return static_cast<std::uint16_t>(byte(at) | (byte(at + 1) << 8));
  }
  std::int16_t i16(std::int64_t at) const { return static_cast<std::int16_t>(u16(at)); }
};

struct Header {
  std::uint8_t type[4] = {0, 0, 0, 0};  // x, y, z, yaw
  std::uint16_t duration_ms = 0;
  std::int64_t body = -1;  // offset of the first control point
};

// Parses the piece at `at`; returns the offset of the next piece, or -1 if this one ends
// the list (duration 0) or there is none.
std::int64_t parse_header(const Reader& r, std::int64_t at, Header* h) {
  *h = Header{};
  if (at < 0) return -1;
  const std::uint8_t b = r.byte(at);
  for (int k = 0; k < 4; ++k) h->type[k] = static_cast<std::uint8_t>((b >> (2 * k)) & 0x03);
  h->duration_ms = r.u16(at + 1);
  h->body = at + 3;
  if (h->duration_ms == 0) return -1;
  int n = 0;
  for (int k = 0; k < 4; ++k) n += kControlPoints[h->type[k]];
  return h->body + 2 * n;
}

// One coordinate's polynomial from its start value and the stored control points at `at`;
// returns the offset after them.
std::int64_t coordinate(const Reader& r, std::int64_t at, std::uint8_t type, float start,
                        float duration, float scale, float out[kPpCoeffs]) {
  float cp[kPpCoeffs];
  const int n = kControlPoints[type] + 1;
  cp[0] = start;
  for (int i = 1; i < n; ++i) {
    cp[i] = static_cast<float>(r.i16(at)) / scale;
    at += 2;
  }
  polybezier(out, duration, cp, n);
  return at;
}

void build_piece(CompressedTraj* traj, const TrajEval& prev_end) {
  const Reader r{traj->mem, traj->mem_size};
  traj->poly = Poly4d{};
  Header h;
  parse_header(r, traj->piece, &h);
  Poly4d& p = traj->poly;
  p.duration = static_cast<float>(h.duration_ms) / kDurationScale;
  std::int64_t at = h.body;
  at = coordinate(r, at, h.type[0], prev_end.pos.x, p.duration, kDistanceScale, p.p[0]);
  at = coordinate(r, at, h.type[1], prev_end.pos.y, p.duration, kDistanceScale, p.p[1]);
  at = coordinate(r, at, h.type[2], prev_end.pos.z, p.duration, kDistanceScale, p.p[2]);
  coordinate(r, at, h.type[3], prev_end.yaw, p.duration, kAngleScale, p.p[3]);
}

void rewind(CompressedTraj* traj) {
  const Reader r{traj->mem, traj->mem_size};
  TrajEval start;
  const std::int64_t s = traj->start;
  start.pos = {r.i16(s) / kDistanceScale, r.i16(s + 2) / kDistanceScale,
               r.i16(s + 4) / kDistanceScale};
  start.yaw = r.i16(s + 6) / kAngleScale;
  traj->piece_t_begin = 0;
  traj->piece = s + 8;
  build_piece(traj, start);
}

void advance(CompressedTraj* traj) {
  const Reader r{traj->mem, traj->mem_size};
  const float d = traj->poly.duration;
  const TrajEval end = poly4d_eval(traj->poly, d);
  traj->piece_t_begin += d;
  Header h;
  traj->piece = parse_header(r, traj->piece, &h);
  build_piece(traj, end);
}

// (1 + d/dt)-free time stretch: coefficient i scaled by duration^-i.
void stretch_time(float p[kPpCoeffs], float duration) {
  const float recip = 1.0f / duration;
  float scale = recip;
  for (int i = 1; i < kPpCoeffs; ++i) {
    p[i] *= scale;
    scale *= recip;
  }
}

}  // namespace

void polybezier(float p[kPpCoeffs], float duration, const float* x, int n) {
  if (n <= 0) return;
  if (n == 1) {
    p[0] = x[0];
    return;
  }
  if (n == 2) {
    p[0] = x[0];
    p[1] = (x[1] - x[0]) / duration;
    for (int i = 2; i < kPpCoeffs; ++i) p[i] = 0;
    return;
  }
  // Bernstein to power basis on 0..1: c_j = n!/(n-j)! sum_i (-1)^(i+j) x_i / (i! (j-i)!).
  const int deg = (n < kPpCoeffs ? n : kPpCoeffs) - 1;
  for (int j = 0; j <= deg; ++j) {
    float c = 0;
    for (int i = 0; i <= j; ++i) {
      const float sign = ((i + j) % 2) ? -1.0f : 1.0f;
      c += sign * x[i] / kFactorial[i] / kFactorial[j - i];
    }
    p[j] = c * kFactorial[deg] / kFactorial[deg - j];
  }
  stretch_time(p, duration);
}

void compressed_load(CompressedTraj* traj, const std::uint8_t* mem, std::uint32_t mem_size,
                     std::uint32_t offset) {
  *traj = CompressedTraj{};
  traj->mem = mem;
  traj->mem_size = mem_size;
  traj->start = offset;
  rewind(traj);
  // The total duration: the pieces' durations up to the end marker.
  const Reader r{mem, mem_size};
  std::uint32_t ms = 0;
  std::int64_t at = traj->piece;
  for (int guard = 0; at >= 0 && guard < static_cast<int>(mem_size); ++guard) {
    Header h;
    const std::int64_t next = parse_header(r, at, &h);
    ms += h.duration_ms;
    at = next;
  }
  traj->duration = static_cast<float>(ms) / kDurationScale;
}

TrajEval compressed_eval(CompressedTraj* traj, float t) {
  if (traj->mem == nullptr) return {};
  if (t < traj->t_begin + traj->piece_t_begin) rewind(traj);
  while (traj->piece >= 0 && t >= traj->t_begin + traj->piece_t_begin + traj->poly.duration) {
    advance(traj);
  }
  TrajEval ev = poly4d_eval(traj->poly, t - (traj->t_begin + traj->piece_t_begin));
  ev.pos = ev.pos + traj->shift;
  return ev;
}

}  // namespace crazysim::fw
