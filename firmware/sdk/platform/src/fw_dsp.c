/* The CMSIS-DSP functions the firmware calls (kalman_core.c and its measurement models,
 * outlierFilter, the controllers), written from their documented behaviour: row-major
 * float matrices, ARM_MATH_SIZE_MISMATCH when the shapes disagree (the library checks them
 * only with ARM_MATH_MATRIX_CHECK, which the firmware does not define; checking costs
 * nothing here), ARM_MATH_SINGULAR from the inverse of a singular matrix. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "arm_math.h"

/* CMSIS's fast sine and cosine (arm_math.h of the SDK says how): sinTable_f32 is
 * sin(2 pi n / 512) with the 8 decimals its source prints, filled at the first call (the
 * module runs one task at a time and has no constructors). */
static float32_t crazysim_sin_table[513];
static int crazysim_sin_table_filled;

static float32_t crazysim_fast_trig(float32_t in, int negative) {
  if (!crazysim_sin_table_filled) {
    for (int k = 0; k <= 512; ++k) {
      char text[32];
      snprintf(text, sizeof text, "%.8f", sin(2.0 * 3.14159265358979 * k / 512));
      crazysim_sin_table[k] = strtof(text, NULL);
    }
    crazysim_sin_table_filled = 1;
  }
  int32_t n = (int32_t)in;
  if (negative) n--;
  in = in - (float32_t)n;
  float32_t findex = 512.0f * in;
  uint16_t index = (uint16_t)findex;
  if (index >= 512) { /* in == 1: the next turn's 0 */
    index = 0;
    findex -= 512.0f;
  }
  const float32_t fract = findex - (float32_t)index;
  return (1.0f - fract) * crazysim_sin_table[index] + fract * crazysim_sin_table[index + 1];
}

float32_t arm_sin_f32(float32_t x) { return crazysim_fast_trig(x * 0.159154943092f, x < 0.0f); }

float32_t arm_cos_f32(float32_t x) {
  const float32_t in = x * 0.159154943092f + 0.25f;
  return crazysim_fast_trig(in, in < 0.0f);
}

void arm_mat_init_f32(arm_matrix_instance_f32 *S, uint16_t nRows, uint16_t nColumns,
                      float32_t *pData) {
  S->numRows = nRows;
  S->numCols = nColumns;
  S->pData = pData;
}

static int same_shape(const arm_matrix_instance_f32 *a, const arm_matrix_instance_f32 *b) {
  return a->numRows == b->numRows && a->numCols == b->numCols;
}

arm_status arm_mat_add_f32(const arm_matrix_instance_f32 *pSrcA,
                           const arm_matrix_instance_f32 *pSrcB, arm_matrix_instance_f32 *pDst) {
  if (!same_shape(pSrcA, pSrcB) || !same_shape(pSrcA, pDst)) return ARM_MATH_SIZE_MISMATCH;
  const unsigned n = (unsigned)pSrcA->numRows * pSrcA->numCols;
  for (unsigned i = 0; i < n; ++i) pDst->pData[i] = pSrcA->pData[i] + pSrcB->pData[i];
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_sub_f32(const arm_matrix_instance_f32 *pSrcA,
                           const arm_matrix_instance_f32 *pSrcB, arm_matrix_instance_f32 *pDst) {
  if (!same_shape(pSrcA, pSrcB) || !same_shape(pSrcA, pDst)) return ARM_MATH_SIZE_MISMATCH;
  const unsigned n = (unsigned)pSrcA->numRows * pSrcA->numCols;
  for (unsigned i = 0; i < n; ++i) pDst->pData[i] = pSrcA->pData[i] - pSrcB->pData[i];
  return ARM_MATH_SUCCESS;
}

/* One row of a product whose B (and so D) has 9 columns: two quads and one more column in
 * registers, each element's sum in the order of j from 0 (CMSIS's order: a product, then a
 * sum, never fused). */
typedef float32_t fw_v4 __attribute__((vector_size(16)));
static inline __attribute__((always_inline)) void row_of_nine(const float32_t *ar,
                                                              const float32_t *b, unsigned k,
                                                              float32_t *dr) {
  fw_v4 acc0 = {0.0f, 0.0f, 0.0f, 0.0f}, acc1 = acc0;
  float32_t t = 0.0f;
#pragma GCC unroll 9
  for (unsigned j = 0; j < k; ++j) {
    const float32_t x = ar[j];
    const fw_v4 xs = {x, x, x, x};
    fw_v4 c0, c1;
    memcpy(&c0, b + j * 9, sizeof c0);
    memcpy(&c1, b + j * 9 + 4, sizeof c1);
    acc0 += xs * c0;
    acc1 += xs * c1;
    t += x * b[j * 9 + 8];
  }
  memcpy(dr, &acc0, sizeof acc0);
  memcpy(dr + 4, &acc1, sizeof acc1);
  dr[8] = t;
}

/* C = A B, A m x k, B k x n. The sums run in float, in the order of k, as the reference
 * (non-vectorised) CMSIS code documents. The destination must not alias a source. */
arm_status arm_mat_mult_f32(const arm_matrix_instance_f32 *pSrcA,
                            const arm_matrix_instance_f32 *pSrcB, arm_matrix_instance_f32 *pDst) {
  const unsigned m = pSrcA->numRows, k = pSrcA->numCols, n = pSrcB->numCols;
  if (pSrcB->numRows != k || pDst->numRows != m || pDst->numCols != n) {
    return ARM_MATH_SIZE_MISMATCH;
  }
  /* Each element sums its products in the order of j from 0, as CMSIS's reference loop
   * does (the same float rounding: a product, then a sum, never fused), but a row at a
   * time and four columns at once: the inner loop runs along a row of B and of the
   * destination, in SSE registers (the Kalman filter's 9x9 products are most of its
   * time). */
  const float32_t *a = pSrcA->pData, *b = pSrcB->pData;
  float32_t *d = pDst->pData;
  enum { kMaxColumns = 32 };
  if (n > kMaxColumns || a == d || b == d) {
    for (unsigned r = 0; r < m; ++r) {
      for (unsigned c = 0; c < n; ++c) {
        float32_t sum = 0.0f;
        for (unsigned j = 0; j < k; ++j) sum += a[r * k + j] * b[j * n + c];
        d[r * n + c] = sum;
      }
    }
    return ARM_MATH_SUCCESS;
  }
  typedef float32_t v4 __attribute__((vector_size(16)));
  if (n == 9) {
    /* The Kalman filter's 9 columns (most of its time): no test inside the loop; the
     * inner dimension unrolled when it is 9 too (a constant for the inlined row). */
    for (unsigned r = 0; r < m; ++r) {
      if (k == 9)
        row_of_nine(a + r * 9, b, 9, d + r * 9);
      else
        row_of_nine(a + r * k, b, k, d + r * 9);
    }
    return ARM_MATH_SUCCESS;
  }
  const unsigned quads = n / 4, rest = n % 4;
  for (unsigned r = 0; r < m; ++r) {
    const float32_t *ar = a + r * k;
    float32_t *dr = d + r * n;
    if (quads <= 3) {
      /* Up to 12 columns (the Kalman filter's 9): three accumulators in registers. */
      v4 acc0 = {0.0f, 0.0f, 0.0f, 0.0f}, acc1 = acc0, acc2 = acc0;
      float32_t t0 = 0.0f, t1 = 0.0f, t2 = 0.0f;
      for (unsigned j = 0; j < k; ++j) {
        const float32_t x = ar[j];
        const v4 xs = {x, x, x, x};
        const float32_t *bj = b + j * n;
        v4 column;
        if (quads > 0) {
          memcpy(&column, bj, sizeof column);
          acc0 += xs * column;
        }
        if (quads > 1) {
          memcpy(&column, bj + 4, sizeof column);
          acc1 += xs * column;
        }
        if (quads > 2) {
          memcpy(&column, bj + 8, sizeof column);
          acc2 += xs * column;
        }
        const float32_t *bt = bj + 4 * quads;
        if (rest > 0) t0 += x * bt[0];
        if (rest > 1) t1 += x * bt[1];
        if (rest > 2) t2 += x * bt[2];
      }
      if (quads > 0) memcpy(dr, &acc0, sizeof acc0);
      if (quads > 1) memcpy(dr + 4, &acc1, sizeof acc1);
      if (quads > 2) memcpy(dr + 8, &acc2, sizeof acc2);
      float32_t *dt = dr + 4 * quads;
      if (rest > 0) dt[0] = t0;
      if (rest > 1) dt[1] = t1;
      if (rest > 2) dt[2] = t2;
      continue;
    }
    v4 acc[kMaxColumns / 4];
    float32_t tail[3] = {0.0f, 0.0f, 0.0f};
    for (unsigned q = 0; q < quads; ++q) acc[q] = (v4){0.0f, 0.0f, 0.0f, 0.0f};
    for (unsigned j = 0; j < k; ++j) {
      const float32_t x = ar[j];
      const v4 xs = {x, x, x, x};
      const float32_t *bj = b + j * n;
      for (unsigned q = 0; q < quads; ++q) {
        v4 column;
        memcpy(&column, bj + 4 * q, sizeof column);
        acc[q] += xs * column;
      }
      for (unsigned c = 0; c < rest; ++c) tail[c] += x * bj[4 * quads + c];
    }
    for (unsigned q = 0; q < quads; ++q) memcpy(dr + 4 * q, &acc[q], sizeof acc[q]);
    for (unsigned c = 0; c < rest; ++c) dr[4 * quads + c] = tail[c];
  }
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_scale_f32(const arm_matrix_instance_f32 *pSrc, float32_t scale,
                             arm_matrix_instance_f32 *pDst) {
  if (!same_shape(pSrc, pDst)) return ARM_MATH_SIZE_MISMATCH;
  const unsigned n = (unsigned)pSrc->numRows * pSrc->numCols;
  for (unsigned i = 0; i < n; ++i) pDst->pData[i] = pSrc->pData[i] * scale;
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_trans_f32(const arm_matrix_instance_f32 *pSrc, arm_matrix_instance_f32 *pDst) {
  const unsigned m = pSrc->numRows, n = pSrc->numCols;
  if (pDst->numRows != n || pDst->numCols != m) return ARM_MATH_SIZE_MISMATCH;
  const float32_t *src = pSrc->pData;
  float32_t *dst = pDst->pData;
  if (m == 9 && n == 9 && src != dst) {
    /* The Kalman filter's: constant bounds, so the compiler lays the copies out. */
#pragma GCC unroll 9
    for (unsigned r = 0; r < 9; ++r) {
#pragma GCC unroll 9
      for (unsigned c = 0; c < 9; ++c) dst[c * 9 + r] = src[r * 9 + c];
    }
    return ARM_MATH_SUCCESS;
  }
  for (unsigned r = 0; r < m; ++r) {
    for (unsigned c = 0; c < n; ++c) dst[c * m + r] = src[r * n + c];
  }
  return ARM_MATH_SUCCESS;
}

/* Gauss-Jordan elimination on [A | I] with partial pivoting (the row of the largest
 * magnitude in the column). The documented contract: the source matrix is overwritten
 * (the library works in place on it), the destination receives the inverse, and a column
 * with no non-zero pivot left gives ARM_MATH_SINGULAR. */
arm_status arm_mat_inverse_f32(const arm_matrix_instance_f32 *pSrc, arm_matrix_instance_f32 *pDst) {
  const unsigned n = pSrc->numRows;
  if (pSrc->numCols != n || pDst->numRows != n || pDst->numCols != n) {
    return ARM_MATH_SIZE_MISMATCH;
  }
  float32_t *a = pSrc->pData, *b = pDst->pData;
  for (unsigned r = 0; r < n; ++r) {
    for (unsigned c = 0; c < n; ++c) b[r * n + c] = r == c ? 1.0f : 0.0f;
  }
  for (unsigned col = 0; col < n; ++col) {
    unsigned pivot = col;
    float32_t best = fabsf(a[col * n + col]);
    for (unsigned r = col + 1; r < n; ++r) {
      if (fabsf(a[r * n + col]) > best) {
        best = fabsf(a[r * n + col]);
        pivot = r;
      }
    }
    if (best == 0.0f) return ARM_MATH_SINGULAR;
    if (pivot != col) {
      for (unsigned c = 0; c < n; ++c) {
        float32_t t = a[col * n + c];
        a[col * n + c] = a[pivot * n + c];
        a[pivot * n + c] = t;
        t = b[col * n + c];
        b[col * n + c] = b[pivot * n + c];
        b[pivot * n + c] = t;
      }
    }
    const float32_t inv = 1.0f / a[col * n + col];
    for (unsigned c = 0; c < n; ++c) {
      a[col * n + c] *= inv;
      b[col * n + c] *= inv;
    }
    for (unsigned r = 0; r < n; ++r) {
      if (r == col) continue;
      const float32_t f = a[r * n + col];
      if (f == 0.0f) continue;
      for (unsigned c = 0; c < n; ++c) {
        a[r * n + c] -= f * a[col * n + c];
        b[r * n + c] -= f * b[col * n + c];
      }
    }
  }
  return ARM_MATH_SUCCESS;
}

/* The vector functions: element by element over blockSize values. */
void arm_add_f32(const float32_t *pSrcA, const float32_t *pSrcB, float32_t *pDst,
                 uint32_t blockSize) {
  for (uint32_t i = 0; i < blockSize; ++i) pDst[i] = pSrcA[i] + pSrcB[i];
}

void arm_sub_f32(const float32_t *pSrcA, const float32_t *pSrcB, float32_t *pDst,
                 uint32_t blockSize) {
  for (uint32_t i = 0; i < blockSize; ++i) pDst[i] = pSrcA[i] - pSrcB[i];
}

void arm_scale_f32(const float32_t *pSrc, float32_t scale, float32_t *pDst, uint32_t blockSize) {
  for (uint32_t i = 0; i < blockSize; ++i) pDst[i] = pSrc[i] * scale;
}

void arm_dot_prod_f32(const float32_t *pSrcA, const float32_t *pSrcB, uint32_t blockSize,
                      float32_t *result) {
  float32_t sum = 0.0f;
  for (uint32_t i = 0; i < blockSize; ++i) sum += pSrcA[i] * pSrcB[i];
  *result = sum;
}
