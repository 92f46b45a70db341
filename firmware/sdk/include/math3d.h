/* 3D vectors, 3x3 matrices and quaternions for controllers (math3d.h), written anew for
 * crazysim with the firmware's names and conventions: every function takes and returns
 * small structs by value; quaternions are (x, y, z, w); rpy is (roll, pitch, yaw) in rad
 * with the aerospace Z-Y-X order. */
#ifndef CRAZYSIM_MATH3D_H_
#define CRAZYSIM_MATH3D_H_

#include <math.h>
#include <stdbool.h>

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
/* An angle in [-pi, pi). */
static inline float normalize_radians(float angle) {
  return fmodf_floored(angle + M_PI_F, 2.0f * M_PI_F) - M_PI_F;
}
/* The signed smallest rotation from `start` to `goal`, in [-pi, pi). */
static inline float shortest_signed_angle_radians(float start, float goal) {
  return normalize_radians(goal - start);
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
static inline struct quat qaxisangle(struct vec axis, float angle) {
  float const s = sinf(angle / 2.0f);
  return quatvw(vscl(s, vnormalize(axis)), cosf(angle / 2.0f));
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
/* Small-angle form: q = normalize(rpy / 2, 1). */
static inline struct quat rpy2quat_small(struct vec rpy) {
  return qnormalize(quatvw(vscl(0.5f, rpy), 1.0f));
}
/* To roll, pitch, yaw (rad). */
static inline struct vec quat2rpy(struct quat q) {
  struct vec rpy;
  rpy.x = atan2f(2.0f * (q.w * q.x + q.y * q.z), 1.0f - 2.0f * (q.x * q.x + q.y * q.y));
  rpy.y = asinf(clamp(2.0f * (q.w * q.y - q.x * q.z), -1.0f, 1.0f));
  rpy.z = atan2f(2.0f * (q.w * q.z + q.x * q.y), 1.0f - 2.0f * (q.y * q.y + q.z * q.z));
  return rpy;
}
static inline struct vec quatimagpart(struct quat q) { return mkvec(q.x, q.y, q.z); }
static inline float quat2angle(struct quat q) { return 2.0f * acosf(clamp(q.w, -1.0f, 1.0f)); }
static inline struct vec quat2axis(struct quat q) {
  float const s = 1.0f / sqrtf(fmaxf(1.0f - q.w * q.w, 1e-12f));
  return vscl(s, quatimagpart(q));
}
static inline struct mat33 quat2rotmat(struct quat q) {
  float const x = q.x, y = q.y, z = q.z, w = q.w;
  struct mat33 m;
  m.m[0][0] = 1 - 2 * (y * y + z * z);
  m.m[0][1] = 2 * (x * y - w * z);
  m.m[0][2] = 2 * (x * z + w * y);
  m.m[1][0] = 2 * (x * y + w * z);
  m.m[1][1] = 1 - 2 * (x * x + z * z);
  m.m[1][2] = 2 * (y * z - w * x);
  m.m[2][0] = 2 * (x * z - w * y);
  m.m[2][1] = 2 * (y * z + w * x);
  m.m[2][2] = 1 - 2 * (x * x + y * y);
  return m;
}
/* The unit quaternion of rotation matrix `m`. */
static inline struct quat mat2quat(struct mat33 m) {
  float const tr = m.m[0][0] + m.m[1][1] + m.m[2][2];
  struct quat q;
  if (tr > 0.0f) {
    float const s = sqrtf(tr + 1.0f) * 2.0f;
    q = mkquat((m.m[2][1] - m.m[1][2]) / s, (m.m[0][2] - m.m[2][0]) / s,
               (m.m[1][0] - m.m[0][1]) / s, 0.25f * s);
  } else if (m.m[0][0] > m.m[1][1] && m.m[0][0] > m.m[2][2]) {
    float const s = sqrtf(1.0f + m.m[0][0] - m.m[1][1] - m.m[2][2]) * 2.0f;
    q = mkquat(0.25f * s, (m.m[0][1] + m.m[1][0]) / s, (m.m[0][2] + m.m[2][0]) / s,
               (m.m[2][1] - m.m[1][2]) / s);
  } else if (m.m[1][1] > m.m[2][2]) {
    float const s = sqrtf(1.0f + m.m[1][1] - m.m[0][0] - m.m[2][2]) * 2.0f;
    q = mkquat((m.m[0][1] + m.m[1][0]) / s, 0.25f * s, (m.m[1][2] + m.m[2][1]) / s,
               (m.m[0][2] - m.m[2][0]) / s);
  } else {
    float const s = sqrtf(1.0f + m.m[2][2] - m.m[0][0] - m.m[1][1]) * 2.0f;
    q = mkquat((m.m[0][2] + m.m[2][0]) / s, (m.m[1][2] + m.m[2][1]) / s, 0.25f * s,
               (m.m[1][0] - m.m[0][1]) / s);
  }
  return q;
}
/* The Hamilton product a * b (b applied first). */
static inline struct quat qqmul(struct quat a, struct quat b) {
  return mkquat(
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
}
static inline struct quat qinv(struct quat q) { return mkquat(-q.x, -q.y, -q.z, q.w); }
static inline struct quat qneg(struct quat q) { return mkquat(-q.x, -q.y, -q.z, -q.w); }
/* The same rotation with w >= 0. */
static inline struct quat qposreal(struct quat q) { return q.w < 0 ? qneg(q) : q; }
/* `v` rotated by the unit quaternion `q`. */
static inline struct vec qvrot(struct quat q, struct vec v) {
  struct vec const u = quatimagpart(q);
  struct vec const t = vscl(2.0f, vcross(u, v));
  return vadd3(v, vscl(q.w, t), vcross(u, t));
}
/* The rotation taking unit vector `a` to unit vector `b`. */
static inline struct quat qvectovec(struct vec a, struct vec b) {
  struct vec const c = vcross(a, b);
  return qnormalize(quatvw(c, 1.0f + vdot(a, b)));
}
static inline float qanglebetween(struct quat a, struct quat b) {
  float const d = fabsf(qdot(a, b));
  return 2.0f * acosf(clamp(d, -1.0f, 1.0f));
}
static inline bool qeq(struct quat a, struct quat b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
/* One step of q' = q + dt/2 q (0, gyro), renormalized; gyro in rad/s (body frame). */
static inline struct quat quat_gyro_update(struct quat q, struct vec gyro, float const dt) {
  struct quat const dq = qqmul(q, quatvw(gyro, 0.0f));
  return qnormalize(mkquat(q.x + 0.5f * dt * dq.x, q.y + 0.5f * dt * dq.y, q.z + 0.5f * dt * dq.z,
                           q.w + 0.5f * dt * dq.w));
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
static inline void qstoref(struct quat q, float *f) {
  f[0] = q.x;
  f[1] = q.y;
  f[2] = q.z;
  f[3] = q.w;
}

#endif /* CRAZYSIM_MATH3D_H_ */
