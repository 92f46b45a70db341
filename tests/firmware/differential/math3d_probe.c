/* Every function of the SDK's math3d.h, wrapped as one signature over floats (the
 * arguments read in order from `i`, the result written to `o`), for
 * tests/firmware/differential/math3d_test.cpp. Compiled twice with the same flags: against
 * the SDK's math3d.h (M3D_PREFIX sdk_) and against the vendored release's
 * src/modules/interface/math3d.h (real_). The wrappers follow the SDK header's functions
 * in its order (generated from its declarations). */
#include <math.h>
#include <stdbool.h>

#include "math3d.h"

#define M3D_CAT2(a, b) a##b
#define M3D_CAT(a, b) M3D_CAT2(a, b)
#define M3D(name) M3D_CAT(M3D_PREFIX, name)

struct m3d_function {
  const char* name;
  void (*fn)(const float* i, float* o);
  int inputs, outputs;
};

static struct vec gv(const float* i) {
  struct vec v;
  v.x = i[0], v.y = i[1], v.z = i[2];
  return v;
}
static struct quat gq(const float* i) {
  struct quat q;
  q.x = i[0], q.y = i[1], q.z = i[2], q.w = i[3];
  return q;
}
static struct mat33 gm(const float* i) {
  struct mat33 m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.m[r][c] = i[3 * r + c];
  }
  return m;
}
/* An index 0..2 from a float input. */
static int gi(float x) { return (int)fabsf(x * 1000.0f) % 3; }
static void pv(float* o, struct vec v) { o[0] = v.x, o[1] = v.y, o[2] = v.z; }
static void pq(float* o, struct quat q) { o[0] = q.x, o[1] = q.y, o[2] = q.z, o[3] = q.w; }
static void pm(float* o, struct mat33 m) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) o[3 * r + c] = m.m[r][c];
  }
}

static void w_fsqr(const float* i, float* o) { o[0] = (float)fsqr(i[0]); }
static void w_radians(const float* i, float* o) { o[0] = (float)radians(i[0]); }
static void w_degrees(const float* i, float* o) { o[0] = (float)degrees(i[0]); }
static void w_clamp(const float* i, float* o) { o[0] = (float)clamp(i[0], i[1], i[2]); }
static void w_fmodf_floored(const float* i, float* o) { o[0] = (float)fmodf_floored(i[0], i[1]); }
static void w_normalize_radians(const float* i, float* o) { o[0] = (float)normalize_radians(i[0]); }
static void w_shortest_signed_angle_radians(const float* i, float* o) {
  o[0] = (float)shortest_signed_angle_radians(i[0], i[1]);
}
static void w_fcloseulps(const float* i, float* o) {
  o[0] = (float)fcloseulps(i[0], i[1], gi(i[2]));
}
static void w_mkvec(const float* i, float* o) { pv(o, mkvec(i[0], i[1], i[2])); }
static void w_vrepeat(const float* i, float* o) { pv(o, vrepeat(i[0])); }
static void w_vzero(const float* i, float* o) { pv(o, vzero()); }
static void w_vbasis(const float* i, float* o) { pv(o, vbasis(gi(i[0]))); }
static void w_vscl(const float* i, float* o) { pv(o, vscl(i[0], gv(i + 1))); }
static void w_vneg(const float* i, float* o) { pv(o, vneg(gv(i + 0))); }
static void w_vdiv(const float* i, float* o) { pv(o, vdiv(gv(i + 0), i[3])); }
static void w_vadd(const float* i, float* o) { pv(o, vadd(gv(i + 0), gv(i + 3))); }
static void w_vsub(const float* i, float* o) { pv(o, vsub(gv(i + 0), gv(i + 3))); }
static void w_vdot(const float* i, float* o) { o[0] = (float)vdot(gv(i + 0), gv(i + 3)); }
static void w_veltmul(const float* i, float* o) { pv(o, veltmul(gv(i + 0), gv(i + 3))); }
static void w_veltdiv(const float* i, float* o) { pv(o, veltdiv(gv(i + 0), gv(i + 3))); }
static void w_veltrecip(const float* i, float* o) { pv(o, veltrecip(gv(i + 0))); }
static void w_vmag2(const float* i, float* o) { o[0] = (float)vmag2(gv(i + 0)); }
static void w_vmag(const float* i, float* o) { o[0] = (float)vmag(gv(i + 0)); }
static void w_vdist2(const float* i, float* o) { o[0] = (float)vdist2(gv(i + 0), gv(i + 3)); }
static void w_vdist(const float* i, float* o) { o[0] = (float)vdist(gv(i + 0), gv(i + 3)); }
static void w_vnormalize(const float* i, float* o) { pv(o, vnormalize(gv(i + 0))); }
static void w_vclampnorm(const float* i, float* o) { pv(o, vclampnorm(gv(i + 0), i[3])); }
static void w_vcross(const float* i, float* o) { pv(o, vcross(gv(i + 0), gv(i + 3))); }
static void w_vprojectunit(const float* i, float* o) { pv(o, vprojectunit(gv(i + 0), gv(i + 3))); }
static void w_vorthunit(const float* i, float* o) { pv(o, vorthunit(gv(i + 0), gv(i + 3))); }
static void w_vabs(const float* i, float* o) { pv(o, vabs(gv(i + 0))); }
static void w_vmin(const float* i, float* o) { pv(o, vmin(gv(i + 0), gv(i + 3))); }
static void w_vmax(const float* i, float* o) { pv(o, vmax(gv(i + 0), gv(i + 3))); }
static void w_vclamp(const float* i, float* o) { pv(o, vclamp(gv(i + 0), gv(i + 3), gv(i + 6))); }
static void w_vclampabs(const float* i, float* o) { pv(o, vclampabs(gv(i + 0), gv(i + 3))); }
static void w_vmaxelt(const float* i, float* o) { o[0] = (float)vmaxelt(gv(i + 0)); }
static void w_vminelt(const float* i, float* o) { o[0] = (float)vminelt(gv(i + 0)); }
static void w_vnorm1(const float* i, float* o) { o[0] = (float)vnorm1(gv(i + 0)); }
static void w_veq(const float* i, float* o) { o[0] = (float)veq(gv(i + 0), gv(i + 3)); }
static void w_vneq(const float* i, float* o) { o[0] = (float)vneq(gv(i + 0), gv(i + 3)); }
static void w_veqepsilon(const float* i, float* o) {
  o[0] = (float)veqepsilon(gv(i + 0), gv(i + 3), i[6]);
}
static void w_visnan(const float* i, float* o) { o[0] = (float)visnan(gv(i + 0)); }
static void w_vless(const float* i, float* o) { o[0] = (float)vless(gv(i + 0), gv(i + 3)); }
static void w_vleq(const float* i, float* o) { o[0] = (float)vleq(gv(i + 0), gv(i + 3)); }
static void w_vgreater(const float* i, float* o) { o[0] = (float)vgreater(gv(i + 0), gv(i + 3)); }
static void w_vgeq(const float* i, float* o) { o[0] = (float)vgeq(gv(i + 0), gv(i + 3)); }
static void w_vadd3(const float* i, float* o) { pv(o, vadd3(gv(i + 0), gv(i + 3), gv(i + 6))); }
static void w_vadd4(const float* i, float* o) {
  pv(o, vadd4(gv(i + 0), gv(i + 3), gv(i + 6), gv(i + 9)));
}
static void w_vsub2(const float* i, float* o) { pv(o, vsub2(gv(i + 0), gv(i + 3), gv(i + 6))); }
static void w_vload(const float* i, float* o) {
  double dd[4] = {i[0], i[1], i[2], i[3]};
  pv(o, vload(dd));
}
static void w_vstore(const float* i, float* o) {
  double dd[4] = {0, 0, 0, 0};
  vstore(gv(i + 0), dd);
  o[0] = (float)dd[0];
  o[1] = (float)dd[1];
  o[2] = (float)dd[2];
}
static void w_vloadf(const float* i, float* o) { pv(o, vloadf(i + 0)); }
static void w_vstoref(const float* i, float* o) { vstoref(gv(i + 0), o); }
static void w_vindex(const float* i, float* o) { o[0] = (float)vindex(gv(i + 0), gi(i[3])); }
static void w_mzero(const float* i, float* o) { pm(o, mzero()); }
static void w_mdiag(const float* i, float* o) { pm(o, mdiag(i[0], i[1], i[2])); }
static void w_meyescl(const float* i, float* o) { pm(o, meyescl(i[0])); }
static void w_meye(const float* i, float* o) { pm(o, meye()); }
static void w_mcolumns(const float* i, float* o) {
  pm(o, mcolumns(gv(i + 0), gv(i + 3), gv(i + 6)));
}
static void w_mrows(const float* i, float* o) { pm(o, mrows(gv(i + 0), gv(i + 3), gv(i + 6))); }
static void w_mcrossmat(const float* i, float* o) { pm(o, mcrossmat(gv(i + 0))); }
static void w_mcolumn(const float* i, float* o) { pv(o, mcolumn(gm(i + 0), gi(i[9]))); }
static void w_mrow(const float* i, float* o) { pv(o, mrow(gm(i + 0), gi(i[9]))); }
static void w_mtranspose(const float* i, float* o) { pm(o, mtranspose(gm(i + 0))); }
static void w_mscl(const float* i, float* o) { pm(o, mscl(i[0], gm(i + 1))); }
static void w_mneg(const float* i, float* o) { pm(o, mneg(gm(i + 0))); }
static void w_madd(const float* i, float* o) { pm(o, madd(gm(i + 0), gm(i + 9))); }
static void w_msub(const float* i, float* o) { pm(o, msub(gm(i + 0), gm(i + 9))); }
static void w_mvmul(const float* i, float* o) { pv(o, mvmul(gm(i + 0), gv(i + 9))); }
static void w_mmul(const float* i, float* o) { pm(o, mmul(gm(i + 0), gm(i + 9))); }
static void w_maddridge(const float* i, float* o) { pm(o, maddridge(gm(i + 0), i[9])); }
static void w_madd3(const float* i, float* o) { pm(o, madd3(gm(i + 0), gm(i + 9), gm(i + 18))); }
static void w_misnan(const float* i, float* o) { o[0] = (float)misnan(gm(i + 0)); }
static void w_set_block33_rowmaj(const float* i, float* o) {
  struct mat33 mm = gm(i);
  set_block33_rowmaj(o, 3, &mm);
}
static void w_maxisangle(const float* i, float* o) { pm(o, maxisangle(gv(i + 0), i[3])); }
static void w_mrotx(const float* i, float* o) { pm(o, mrotx(i[0])); }
static void w_mroty(const float* i, float* o) { pm(o, mroty(i[0])); }
static void w_mrotz(const float* i, float* o) { pm(o, mrotz(i[0])); }
static void w_mkquat(const float* i, float* o) { pq(o, mkquat(i[0], i[1], i[2], i[3])); }
static void w_quatvw(const float* i, float* o) { pq(o, quatvw(gv(i + 0), i[3])); }
static void w_qeye(const float* i, float* o) { pq(o, qeye()); }
static void w_qaxisangle(const float* i, float* o) { pq(o, qaxisangle(gv(i + 0), i[3])); }
static void w_qdot(const float* i, float* o) { o[0] = (float)qdot(gq(i + 0), gq(i + 4)); }
static void w_qnormalize(const float* i, float* o) { pq(o, qnormalize(gq(i + 0))); }
static void w_rpy2quat(const float* i, float* o) { pq(o, rpy2quat(gv(i + 0))); }
static void w_rpy2quat_small(const float* i, float* o) { pq(o, rpy2quat_small(gv(i + 0))); }
static void w_quat2rpy(const float* i, float* o) { pv(o, quat2rpy(gq(i + 0))); }
static void w_quatimagpart(const float* i, float* o) { pv(o, quatimagpart(gq(i + 0))); }
static void w_quat2angle(const float* i, float* o) { o[0] = (float)quat2angle(gq(i + 0)); }
static void w_quat2axis(const float* i, float* o) { pv(o, quat2axis(gq(i + 0))); }
static void w_quat2rotmat(const float* i, float* o) { pm(o, quat2rotmat(gq(i + 0))); }
static void w_mat2quat(const float* i, float* o) { pq(o, mat2quat(gm(i + 0))); }
static void w_qqmul(const float* i, float* o) { pq(o, qqmul(gq(i + 0), gq(i + 4))); }
static void w_qinv(const float* i, float* o) { pq(o, qinv(gq(i + 0))); }
static void w_qneg(const float* i, float* o) { pq(o, qneg(gq(i + 0))); }
static void w_qposreal(const float* i, float* o) { pq(o, qposreal(gq(i + 0))); }
static void w_qvrot(const float* i, float* o) { pv(o, qvrot(gq(i + 0), gv(i + 4))); }
static void w_qvectovec(const float* i, float* o) { pq(o, qvectovec(gv(i + 0), gv(i + 3))); }
static void w_qanglebetween(const float* i, float* o) {
  o[0] = (float)qanglebetween(gq(i + 0), gq(i + 4));
}
static void w_qeq(const float* i, float* o) { o[0] = (float)qeq(gq(i + 0), gq(i + 4)); }
static void w_quat_gyro_update(const float* i, float* o) {
  pq(o, quat_gyro_update(gq(i + 0), gv(i + 4), i[7]));
}
static void w_qnlerp(const float* i, float* o) { pq(o, qnlerp(gq(i + 0), gq(i + 4), i[8])); }
static void w_qslerp(const float* i, float* o) { pq(o, qslerp(gq(i + 0), gq(i + 4), i[8])); }
static void w_qloadf(const float* i, float* o) { pq(o, qloadf(i + 0)); }
static void w_qload(const float* i, float* o) {
  double dd[4] = {i[0], i[1], i[2], i[3]};
  pq(o, qload(dd));
}
static void w_qstore(const float* i, float* o) {
  double dd[4] = {0, 0, 0, 0};
  qstore(gq(i + 0), dd);
  o[0] = (float)dd[0];
  o[1] = (float)dd[1];
  o[2] = (float)dd[2];
  o[3] = (float)dd[3];
}
static void w_qstoref(const float* i, float* o) { qstoref(gq(i + 0), o); }

const struct m3d_function M3D(functions)[] = {
    {"fsqr", w_fsqr, 1, 1},
    {"radians", w_radians, 1, 1},
    {"degrees", w_degrees, 1, 1},
    {"clamp", w_clamp, 3, 1},
    {"fmodf_floored", w_fmodf_floored, 2, 1},
    {"normalize_radians", w_normalize_radians, 1, 1},
    {"shortest_signed_angle_radians", w_shortest_signed_angle_radians, 2, 1},
    {"fcloseulps", w_fcloseulps, 3, 1},
    {"mkvec", w_mkvec, 3, 3},
    {"vrepeat", w_vrepeat, 1, 3},
    {"vzero", w_vzero, 0, 3},
    {"vbasis", w_vbasis, 1, 3},
    {"vscl", w_vscl, 4, 3},
    {"vneg", w_vneg, 3, 3},
    {"vdiv", w_vdiv, 4, 3},
    {"vadd", w_vadd, 6, 3},
    {"vsub", w_vsub, 6, 3},
    {"vdot", w_vdot, 6, 1},
    {"veltmul", w_veltmul, 6, 3},
    {"veltdiv", w_veltdiv, 6, 3},
    {"veltrecip", w_veltrecip, 3, 3},
    {"vmag2", w_vmag2, 3, 1},
    {"vmag", w_vmag, 3, 1},
    {"vdist2", w_vdist2, 6, 1},
    {"vdist", w_vdist, 6, 1},
    {"vnormalize", w_vnormalize, 3, 3},
    {"vclampnorm", w_vclampnorm, 4, 3},
    {"vcross", w_vcross, 6, 3},
    {"vprojectunit", w_vprojectunit, 6, 3},
    {"vorthunit", w_vorthunit, 6, 3},
    {"vabs", w_vabs, 3, 3},
    {"vmin", w_vmin, 6, 3},
    {"vmax", w_vmax, 6, 3},
    {"vclamp", w_vclamp, 9, 3},
    {"vclampabs", w_vclampabs, 6, 3},
    {"vmaxelt", w_vmaxelt, 3, 1},
    {"vminelt", w_vminelt, 3, 1},
    {"vnorm1", w_vnorm1, 3, 1},
    {"veq", w_veq, 6, 1},
    {"vneq", w_vneq, 6, 1},
    {"veqepsilon", w_veqepsilon, 7, 1},
    {"visnan", w_visnan, 3, 1},
    {"vless", w_vless, 6, 1},
    {"vleq", w_vleq, 6, 1},
    {"vgreater", w_vgreater, 6, 1},
    {"vgeq", w_vgeq, 6, 1},
    {"vadd3", w_vadd3, 9, 3},
    {"vadd4", w_vadd4, 12, 3},
    {"vsub2", w_vsub2, 9, 3},
    {"vload", w_vload, 3, 3},
    {"vstore", w_vstore, 3, 3},
    {"vloadf", w_vloadf, 3, 3},
    {"vstoref", w_vstoref, 3, 3},
    {"vindex", w_vindex, 4, 1},
    {"mzero", w_mzero, 0, 9},
    {"mdiag", w_mdiag, 3, 9},
    {"meyescl", w_meyescl, 1, 9},
    {"meye", w_meye, 0, 9},
    {"mcolumns", w_mcolumns, 9, 9},
    {"mrows", w_mrows, 9, 9},
    {"mcrossmat", w_mcrossmat, 3, 9},
    {"mcolumn", w_mcolumn, 10, 3},
    {"mrow", w_mrow, 10, 3},
    {"mtranspose", w_mtranspose, 9, 9},
    {"mscl", w_mscl, 10, 9},
    {"mneg", w_mneg, 9, 9},
    {"madd", w_madd, 18, 9},
    {"msub", w_msub, 18, 9},
    {"mvmul", w_mvmul, 12, 3},
    {"mmul", w_mmul, 18, 9},
    {"maddridge", w_maddridge, 10, 9},
    {"madd3", w_madd3, 27, 9},
    {"misnan", w_misnan, 9, 1},
    {"set_block33_rowmaj", w_set_block33_rowmaj, 9, 9},
    {"maxisangle", w_maxisangle, 4, 9},
    {"mrotx", w_mrotx, 1, 9},
    {"mroty", w_mroty, 1, 9},
    {"mrotz", w_mrotz, 1, 9},
    {"mkquat", w_mkquat, 4, 4},
    {"quatvw", w_quatvw, 4, 4},
    {"qeye", w_qeye, 0, 4},
    {"qaxisangle", w_qaxisangle, 4, 4},
    {"qdot", w_qdot, 8, 1},
    {"qnormalize", w_qnormalize, 4, 4},
    {"rpy2quat", w_rpy2quat, 3, 4},
    {"rpy2quat_small", w_rpy2quat_small, 3, 4},
    {"quat2rpy", w_quat2rpy, 4, 3},
    {"quatimagpart", w_quatimagpart, 4, 3},
    {"quat2angle", w_quat2angle, 4, 1},
    {"quat2axis", w_quat2axis, 4, 3},
    {"quat2rotmat", w_quat2rotmat, 4, 9},
    {"mat2quat", w_mat2quat, 9, 4},
    {"qqmul", w_qqmul, 8, 4},
    {"qinv", w_qinv, 4, 4},
    {"qneg", w_qneg, 4, 4},
    {"qposreal", w_qposreal, 4, 4},
    {"qvrot", w_qvrot, 7, 3},
    {"qvectovec", w_qvectovec, 6, 4},
    {"qanglebetween", w_qanglebetween, 8, 1},
    {"qeq", w_qeq, 8, 1},
    {"quat_gyro_update", w_quat_gyro_update, 8, 4},
    {"qnlerp", w_qnlerp, 9, 4},
    {"qslerp", w_qslerp, 9, 4},
    {"qloadf", w_qloadf, 4, 4},
    {"qload", w_qload, 4, 4},
    {"qstore", w_qstore, 4, 4},
    {"qstoref", w_qstoref, 4, 4},
};
const int M3D(function_count) = sizeof M3D(functions) / sizeof M3D(functions)[0];
