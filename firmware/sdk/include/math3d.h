/* 3D vectors, 3x3 matrices and quaternions for controllers (math3d.h), written anew for
 * crazysim with the firmware's names and conventions: every function takes and returns
 * small structs by value; quaternions are (x, y, z, w); rpy is (roll, pitch, yaw) in rad
 * with the aerospace Z-Y-X order. */
#ifndef CRAZYSIM_MATH3D_H_
#define CRAZYSIM_MATH3D_H_

#include <math.h>
#include <stdbool.h>
#include <string.h>

#define M_PI_F (3.14159265358979323846f)
#define M_1_PI_F (0.31830988618379067154f)
#define M_PI_2_F (1.57079632679f)

/* Scalars */
static inline float fsqr(float x) { return x * x; }
static inline float radians(float degrees) { return (M_PI_F / 180.0f) * degrees; }
static inline float degrees(float radians) { return (180.0f / M_PI_F) * radians; }
static inline float clamp(float value, float min, float max) {
  return value < min ? min : (value > max ? max : value);
}
/* The floored remainder: fmodf_floored(-1, 3) == 2. */
static inline float fmodf_floored(float x, float n) { return x - floorf(x / n) * n; }
/* An angle in [-pi, pi]: the truncated remainder around the pi of the angle's own sign. */
static inline float normalize_radians(float angle) {
  float const signed_pi = copysignf(M_PI_F, angle);
  return fmodf(angle + signed_pi, 2 * M_PI_F) - signed_pi;
}
/* The signed smallest rotation from `start` to `goal`, in [-pi, pi): the floored remainder. */
static inline float shortest_signed_angle_radians(float start, float goal) {
  return fmodf_floored(goal - start + M_PI_F, 2 * M_PI_F) - M_PI_F;
}
/* a and b within `ulps` representable floats of each other (of the same sign; 0 == -0). */
static inline bool fcloseulps(float a, float b, int ulps) {
  if ((a < 0.0f) != (b < 0.0f)) return a == b;
  int ia, ib;
  memcpy(&ia, &a, sizeof ia);
  memcpy(&ib, &b, sizeof ib);
  return fabsf((float)(ia - ib)) <= ulps;
}

/* Vectors */
struct vec {
  float x;
  float y;
  float z;
};

static inline struct vec mkvec(float x, float y, float z) {
  struct vec v = {x, y, z};
  return v;
}
static inline struct vec vrepeat(float x) { return mkvec(x, x, x); }
static inline struct vec vzero(void) { return vrepeat(0.0f); }
static inline struct vec vbasis(int i) {
  return mkvec(i == 0 ? 1.0f : 0.0f, i == 1 ? 1.0f : 0.0f, i == 2 ? 1.0f : 0.0f);
}
static inline struct vec vscl(float s, struct vec v) { return mkvec(s * v.x, s * v.y, s * v.z); }
static inline struct vec vneg(struct vec v) { return mkvec(-v.x, -v.y, -v.z); }
static inline struct vec vdiv(struct vec v, float s) { return vscl(1.0f / s, v); }
static inline struct vec vadd(struct vec a, struct vec b) {
  return mkvec(a.x + b.x, a.y + b.y, a.z + b.z);
}
static inline struct vec vsub(struct vec a, struct vec b) {
  return mkvec(a.x - b.x, a.y - b.y, a.z - b.z);
}
static inline float vdot(struct vec a, struct vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline struct vec veltmul(struct vec a, struct vec b) {
  return mkvec(a.x * b.x, a.y * b.y, a.z * b.z);
}
static inline struct vec veltdiv(struct vec a, struct vec b) {
  return mkvec(a.x / b.x, a.y / b.y, a.z / b.z);
}
static inline struct vec veltrecip(struct vec a) {
  return mkvec(1.0f / a.x, 1.0f / a.y, 1.0f / a.z);
}
static inline float vmag2(struct vec v) { return vdot(v, v); }
static inline float vmag(struct vec v) { return sqrtf(vmag2(v)); }
static inline float vdist2(struct vec a, struct vec b) { return vmag2(vsub(a, b)); }
static inline float vdist(struct vec a, struct vec b) { return sqrtf(vdist2(a, b)); }
static inline struct vec vnormalize(struct vec v) { return vdiv(v, vmag(v)); }
/* `v` shortened to at most `maxnorm`. */
static inline struct vec vclampnorm(struct vec v, float maxnorm) {
  float const norm = vmag(v);
  return norm > maxnorm ? vscl(maxnorm / norm, v) : v;
}
static inline struct vec vcross(struct vec a, struct vec b) {
  return mkvec(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
/* The component of `v` along the unit vector `u`, and the rest. */
static inline struct vec vprojectunit(struct vec v, struct vec u) { return vscl(vdot(v, u), u); }
static inline struct vec vorthunit(struct vec v, struct vec u) {
  return vsub(v, vprojectunit(v, u));
}
static inline struct vec vabs(struct vec v) { return mkvec(fabsf(v.x), fabsf(v.y), fabsf(v.z)); }
static inline struct vec vmin(struct vec a, struct vec b) {
  return mkvec(fminf(a.x, b.x), fminf(a.y, b.y), fminf(a.z, b.z));
}
static inline struct vec vmax(struct vec a, struct vec b) {
  return mkvec(fmaxf(a.x, b.x), fmaxf(a.y, b.y), fmaxf(a.z, b.z));
}
/* Element-wise clamp into [lower, upper], and into [-abs_upper, abs_upper]. */
static inline struct vec vclamp(struct vec v, struct vec lower, struct vec upper) {
  return vmin(upper, vmax(v, lower));
}
static inline struct vec vclampabs(struct vec v, struct vec abs_upper) {
  return vclamp(v, vneg(abs_upper), abs_upper);
}
static inline float vmaxelt(struct vec v) { return fmaxf(fmaxf(v.x, v.y), v.z); }
static inline float vminelt(struct vec v) { return fminf(fminf(v.x, v.y), v.z); }
static inline float vnorm1(struct vec v) { return fabsf(v.x) + fabsf(v.y) + fabsf(v.z); }
static inline bool veq(struct vec a, struct vec b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
static inline bool vneq(struct vec a, struct vec b) { return !veq(a, b); }
static inline bool veqepsilon(struct vec a, struct vec b, float epsilon) {
  struct vec const d = vabs(vsub(a, b));
  return d.x < epsilon && d.y < epsilon && d.z < epsilon;
}
static inline bool visnan(struct vec v) { return isnan(v.x) || isnan(v.y) || isnan(v.z); }
/* Element-wise comparisons, true when all three hold. */
static inline bool vless(struct vec a, struct vec b) { return a.x < b.x && a.y < b.y && a.z < b.z; }
static inline bool vleq(struct vec a, struct vec b) {
  return a.x <= b.x && a.y <= b.y && a.z <= b.z;
}
static inline bool vgreater(struct vec a, struct vec b) {
  return a.x > b.x && a.y > b.y && a.z > b.z;
}
static inline bool vgeq(struct vec a, struct vec b) {
  return a.x >= b.x && a.y >= b.y && a.z >= b.z;
}
static inline struct vec vadd3(struct vec a, struct vec b, struct vec c) {
  return vadd(vadd(a, b), c);
}
static inline struct vec vadd4(struct vec a, struct vec b, struct vec c, struct vec d) {
  return vadd(vadd(a, b), vadd(c, d));
}
static inline struct vec vsub2(struct vec a, struct vec b, struct vec c) {
  return vsub(vsub(a, b), c);
}
/* To and from arrays of 3 floats (and of doubles for vload/vstore). */
static inline struct vec vload(double const *d) {
  return mkvec((float)d[0], (float)d[1], (float)d[2]);
}
static inline void vstore(struct vec v, double *d) {
  d[0] = (double)v.x;
  d[1] = (double)v.y;
  d[2] = (double)v.z;
}
static inline struct vec vloadf(float const *f) { return mkvec(f[0], f[1], f[2]); }
static inline void vstoref(struct vec v, float *f) {
  f[0] = v.x;
  f[1] = v.y;
  f[2] = v.z;
}
static inline float vindex(struct vec v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }

/* 3x3 matrices, row-major: m[row][column]. */
struct mat33 {
  float m[3][3];
};

static inline struct mat33 mzero(void) {
  struct mat33 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.m[i][j] = 0.0f;
  }
  return m;
}
static inline struct mat33 mdiag(float a, float b, float c) {
  struct mat33 m = mzero();
  m.m[0][0] = a;
  m.m[1][1] = b;
  m.m[2][2] = c;
  return m;
}
static inline struct mat33 meyescl(float a) { return mdiag(a, a, a); }
static inline struct mat33 meye(void) { return meyescl(1.0f); }
static inline struct mat33 mcolumns(struct vec a, struct vec b, struct vec c) {
  struct mat33 m;
  m.m[0][0] = a.x;
  m.m[1][0] = a.y;
  m.m[2][0] = a.z;
  m.m[0][1] = b.x;
  m.m[1][1] = b.y;
  m.m[2][1] = b.z;
  m.m[0][2] = c.x;
  m.m[1][2] = c.y;
  m.m[2][2] = c.z;
  return m;
}
static inline struct mat33 mrows(struct vec a, struct vec b, struct vec c) {
  struct mat33 m;
  vstoref(a, m.m[0]);
  vstoref(b, m.m[1]);
  vstoref(c, m.m[2]);
  return m;
}
/* The matrix of v x (.). */
static inline struct mat33 mcrossmat(struct vec v) {
  struct mat33 m;
  m.m[0][0] = 0.0f;
  m.m[0][1] = -v.z;
  m.m[0][2] = v.y;
  m.m[1][0] = v.z;
  m.m[1][1] = 0.0f;
  m.m[1][2] = -v.x;
  m.m[2][0] = -v.y;
  m.m[2][1] = v.x;
  m.m[2][2] = 0.0f;
  return m;
}
static inline struct vec mcolumn(struct mat33 m, int col) {
  return mkvec(m.m[0][col], m.m[1][col], m.m[2][col]);
}
static inline struct vec mrow(struct mat33 m, int row) { return vloadf(m.m[row]); }
static inline struct mat33 mtranspose(struct mat33 m) {
  struct mat33 t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.m[i][j] = m.m[j][i];
  }
  return t;
}
static inline struct mat33 mscl(float s, struct mat33 a) {
  struct mat33 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[i][j] = s * a.m[i][j];
  }
  return r;
}
static inline struct mat33 mneg(struct mat33 a) { return mscl(-1.0f, a); }
static inline struct mat33 madd(struct mat33 a, struct mat33 b) {
  struct mat33 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] + b.m[i][j];
  }
  return r;
}
static inline struct mat33 msub(struct mat33 a, struct mat33 b) { return madd(a, mneg(b)); }
static inline struct vec mvmul(struct mat33 a, struct vec v) {
  return mkvec(vdot(mrow(a, 0), v), vdot(mrow(a, 1), v), vdot(mrow(a, 2), v));
}
static inline struct mat33 mmul(struct mat33 a, struct mat33 b) {
  struct mat33 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      float s = 0.0f;
      for (int k = 0; k < 3; ++k) s += a.m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  }
  return r;
}
static inline struct mat33 maddridge(struct mat33 a, float d) {
  a.m[0][0] += d;
  a.m[1][1] += d;
  a.m[2][2] += d;
  return a;
}
static inline struct mat33 madd3(struct mat33 a, struct mat33 b, struct mat33 c) {
  return madd(madd(a, b), c);
}
static inline bool misnan(struct mat33 m) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (isnan(m.m[r][c])) return true;
    }
  }
  return false;
}
/* `m` written row by row into a larger row-major matrix whose rows are `stride` apart. */
static inline void set_block33_rowmaj(float *block, int stride, struct mat33 const *m) {
  for (int r = 0; r < 3; ++r, block += stride) {
    for (int c = 0; c < 3; ++c) block[c] = m->m[r][c];
  }
}
/* Rotation by `angle` rad about the unit axis `axis` (Rodrigues). */
static inline struct mat33 maxisangle(struct vec axis, float angle) {
  struct mat33 const K = mcrossmat(axis);
  return madd3(meye(), mscl(sinf(angle), K), mscl(1.0f - cosf(angle), mmul(K, K)));
}
static inline struct mat33 mrotx(float angle) { return maxisangle(mkvec(1, 0, 0), angle); }
static inline struct mat33 mroty(float angle) { return maxisangle(mkvec(0, 1, 0), angle); }
static inline struct mat33 mrotz(float angle) { return maxisangle(mkvec(0, 0, 1), angle); }

/* Quaternions (x, y, z, w). */
struct quat {
  float x;
  float y;
  float z;
  float w;
};

static inline struct quat mkquat(float x, float y, float z, float w) {
  struct quat q = {x, y, z, w};
  return q;
}
static inline struct quat quatvw(struct vec v, float w) { return mkquat(v.x, v.y, v.z, w); }
static inline struct quat qeye(void) { return mkquat(0, 0, 0, 1); }
/* The rotation by `angle` (rad) about `axis` (any length). */
static inline struct quat qaxisangle(struct vec axis, float angle) {
  float const s = sinf(angle / 2) / vmag(axis);
  return mkquat(s * axis.x, s * axis.y, s * axis.z, cosf(angle / 2));
}
static inline float qdot(struct quat a, struct quat b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
static inline struct quat qnormalize(struct quat q) {
  float const s = 1.0f / sqrtf(qdot(q, q));
  return mkquat(s * q.x, s * q.y, s * q.z, s * q.w);
}
/* From roll, pitch, yaw (rad; rotation = Rz(yaw) Ry(pitch) Rx(roll)). */
static inline struct quat rpy2quat(struct vec rpy) {
  float const cr = cosf(rpy.x / 2.0f), sr = sinf(rpy.x / 2.0f);
  float const cp = cosf(rpy.y / 2.0f), sp = sinf(rpy.y / 2.0f);
  float const cy = cosf(rpy.z / 2.0f), sy = sinf(rpy.z / 2.0f);
  return mkquat(sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy);
}
/* Small-angle form without trigonometry: (rpy / 2, sqrt(1 - |rpy|^2 / 4)) while that is
 * real, else (rpy, 2) / 2 scaled to unit length. */
static inline struct quat rpy2quat_small(struct vec rpy) {
  float const q2 = vmag2(rpy) / 4.0f;
  if (q2 < 1) return quatvw(vdiv(rpy, 2), sqrtf(1.0f - q2));
  float const w = 1.0f / sqrtf(1.0f + q2);
  return quatvw(vscl(w / 2, rpy), w);
}
/* To roll, pitch, yaw (rad). The pitch's sine is not clamped: a quaternion far from unit
 * length gives NaN, as the real one. */
static inline struct vec quat2rpy(struct quat q) {
  struct vec rpy;
  rpy.x = atan2f(2.0f * (q.w * q.x + q.y * q.z), 1 - 2 * (fsqr(q.x) + fsqr(q.y)));
  rpy.y = asinf(2.0f * (q.w * q.y - q.x * q.z));
  rpy.z = atan2f(2.0f * (q.w * q.z + q.x * q.y), 1 - 2 * (fsqr(q.y) + fsqr(q.z)));
  return rpy;
}
static inline struct vec quatimagpart(struct quat q) { return mkvec(q.x, q.y, q.z); }
/* The rotation angle, in (-pi, pi] (w outside [-1, 1] gives NaN). */
static inline float quat2angle(struct quat q) {
  float angle = 2 * acosf(q.w);
  if (angle > M_PI_F) angle -= 2.0f * M_PI_F;
  return angle;
}
/* The rotation axis (not defined for the identity: 1 / 0). */
static inline struct vec quat2axis(struct quat q) {
  float const s = 1.0f / sqrtf(1.0f - q.w * q.w);
  return vscl(s, quatimagpart(q));
}
static inline struct mat33 quat2rotmat(struct quat q) {
  float const x = q.x, y = q.y, z = q.z, w = q.w;
  struct mat33 m;
  m.m[0][0] = 1 - 2 * y * y - 2 * z * z;
  m.m[0][1] = 2 * x * y - 2 * z * w;
  m.m[0][2] = 2 * x * z + 2 * y * w;
  m.m[1][0] = 2 * x * y + 2 * z * w;
  m.m[1][1] = 1 - 2 * x * x - 2 * z * z;
  m.m[1][2] = 2 * y * z - 2 * x * w;
  m.m[2][0] = 2 * x * z - 2 * y * w;
  m.m[2][1] = 2 * y * z + 2 * x * w;
  m.m[2][2] = 1 - 2 * x * x - 2 * y * y;
  return m;
}
/* The quaternion of rotation matrix `m` (w >= 0): each magnitude from the diagonal, the
 * signs of x, y, z from the off-diagonal differences. */
static inline struct quat mat2quat(struct mat33 m) {
  float const w = sqrtf(fmaxf(0.0f, 1.0f + m.m[0][0] + m.m[1][1] + m.m[2][2])) / 2.0f;
  float x = sqrtf(fmaxf(0.0f, 1.0f + m.m[0][0] - m.m[1][1] - m.m[2][2])) / 2.0f;
  float y = sqrtf(fmaxf(0.0f, 1.0f - m.m[0][0] + m.m[1][1] - m.m[2][2])) / 2.0f;
  float z = sqrtf(fmaxf(0.0f, 1.0f - m.m[0][0] - m.m[1][1] + m.m[2][2])) / 2.0f;
  x = copysignf(x, m.m[2][1] - m.m[1][2]);
  y = copysignf(y, m.m[0][2] - m.m[2][0]);
  z = copysignf(z, m.m[1][0] - m.m[0][1]);
  return mkquat(x, y, z, w);
}
/* The firmware's product qqmul(q, p): in Hamilton's notation p * q, so q is applied first
 * (the real math3d's order; not q * p). */
static inline struct quat qqmul(struct quat q, struct quat p) {
  float const x = q.w * p.x + q.z * p.y - q.y * p.z + q.x * p.w;
  float const y = -q.z * p.x + q.w * p.y + q.x * p.z + q.y * p.w;
  float const z = q.y * p.x - q.x * p.y + q.w * p.z + q.z * p.w;
  float const w = -q.x * p.x - q.y * p.y - q.z * p.z + q.w * p.w;
  return mkquat(x, y, z, w);
}
static inline struct quat qinv(struct quat q) { return mkquat(-q.x, -q.y, -q.z, q.w); }
static inline struct quat qneg(struct quat q) { return mkquat(-q.x, -q.y, -q.z, -q.w); }
/* The same rotation with w >= 0. */
static inline struct quat qposreal(struct quat q) { return q.w < 0 ? qneg(q) : q; }
/* `v` rotated by the unit quaternion `q`. */
static inline struct vec qvrot(struct quat q, struct vec v) {
  struct vec const u = quatimagpart(q);
  return vadd3(vscl(2.0f * vdot(u, v), u), vscl(q.w * q.w - vmag2(u), v),
               vscl(2.0f * q.w, vcross(u, v)));
}
/* The rotation taking unit vector `a` to unit vector `b` about their normal, from the half
 * angle's sine and cosine; parallel vectors give the identity, opposite ones (0, 0, 0, 0). */
static inline struct quat qvectovec(struct vec a, struct vec b) {
  struct vec const axis = vcross(a, b);
  float const sin_angle = vmag(axis);
  float const cos_angle = vdot(a, b);
  if (sin_angle < 1e-6f) return cos_angle > 0.0f ? qeye() : mkquat(0.0f, 0.0f, 0.0f, 0.0f);
  float const half_cos = 0.5f * cos_angle;
  float const sin_half = sqrtf(fmaxf(0.5f - half_cos, 0.0f));
  float const cos_half = sqrtf(fmaxf(0.5f + half_cos, 0.0f));
  return quatvw(vscl(sin_half / sin_angle, axis), cos_half);
}
/* As the real one: its guards compare with 1 - 1e9 and -1 + 1e9 (not 1e-9), so any finite
 * pair of quaternions gives 0 and only NaN reaches acosf. */
static inline float qanglebetween(struct quat a, struct quat b) {
  float const d = qdot(qposreal(a), qposreal(b));
  if (d > 1.0f - 1e9f) return 0.0f;
  if (d < -1.0f + 1e9f) return M_PI_F;
  return acosf(d);
}
static inline bool qeq(struct quat a, struct quat b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
/* One first-order step of the attitude by the body rates `gyro` (rad/s) over dt: q plus
 * dt/2 times q (x) (gyro, 0). Not renormalised (as the real one): call qnormalize. */
static inline struct quat quat_gyro_update(struct quat q, struct vec gyro, float const dt) {
  float const r = (dt / 2) * gyro.x, p = (dt / 2) * gyro.y, y = (dt / 2) * gyro.z;
  return mkquat(q.x + y * q.y - p * q.z + r * q.w, -y * q.x + q.y + r * q.z + p * q.w,
                p * q.x - r * q.y + q.z + y * q.w, -r * q.x - p * q.y - y * q.z + q.w);
}
/* Normalized linear and spherical interpolation from a (t = 0) to b (t = 1). */
static inline struct quat qnlerp(struct quat a, struct quat b, float t) {
  float const s = 1.0f - t;
  return qnormalize(
      mkquat(s * a.x + t * b.x, s * a.y + t * b.y, s * a.z + t * b.z, s * a.w + t * b.w));
}
static inline struct quat qslerp(struct quat a, struct quat b, float t) {
  float dp = qdot(a, b);
  if (dp < 0) {
    b = qneg(b);
    dp = -dp;
  }
  if (dp > 0.99f) return qnlerp(a, b, t);
  float const theta = acosf(dp);
  float const sa = sinf((1.0f - t) * theta) / sinf(theta), sb = sinf(t * theta) / sinf(theta);
  return mkquat(sa * a.x + sb * b.x, sa * a.y + sb * b.y, sa * a.z + sb * b.z, sa * a.w + sb * b.w);
}
static inline struct quat qloadf(float const *f) { return mkquat(f[0], f[1], f[2], f[3]); }
static inline struct quat qload(double const *d) {
  return mkquat((float)d[0], (float)d[1], (float)d[2], (float)d[3]);
}
static inline void qstore(struct quat q, double *d) {
  d[0] = q.x;
  d[1] = q.y;
  d[2] = q.z;
  d[3] = q.w;
}
static inline void qstoref(struct quat q, float *f) {
  f[0] = q.x;
  f[1] = q.y;
  f[2] = q.z;
  f[3] = q.w;
}

#endif /* CRAZYSIM_MATH3D_H_ */
