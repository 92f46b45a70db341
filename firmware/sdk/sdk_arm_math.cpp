// arm_math.h's matrix functions, written anew (row-major float matrices, the CMSIS-DSP
// size checks and return codes).
#include <cmath>
#include <utility>

#include "arm_math.h"

extern "C" {

void arm_mat_init_f32(arm_matrix_instance_f32* S, uint16_t rows, uint16_t cols, float32_t* data) {
  S->numRows = rows;
  S->numCols = cols;
  S->pData = data;
}

arm_status arm_mat_add_f32(const arm_matrix_instance_f32* a, const arm_matrix_instance_f32* b,
                           arm_matrix_instance_f32* out) {
  if (a->numRows != b->numRows || a->numCols != b->numCols || a->numRows != out->numRows ||
      a->numCols != out->numCols) {
    return ARM_MATH_SIZE_MISMATCH;
  }
  const int n = a->numRows * a->numCols;
  for (int i = 0; i < n; ++i) out->pData[i] = a->pData[i] + b->pData[i];
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_sub_f32(const arm_matrix_instance_f32* a, const arm_matrix_instance_f32* b,
                           arm_matrix_instance_f32* out) {
  if (a->numRows != b->numRows || a->numCols != b->numCols || a->numRows != out->numRows ||
      a->numCols != out->numCols) {
    return ARM_MATH_SIZE_MISMATCH;
  }
  const int n = a->numRows * a->numCols;
  for (int i = 0; i < n; ++i) out->pData[i] = a->pData[i] - b->pData[i];
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_mult_f32(const arm_matrix_instance_f32* a, const arm_matrix_instance_f32* b,
                            arm_matrix_instance_f32* out) {
  if (a->numCols != b->numRows || a->numRows != out->numRows || b->numCols != out->numCols) {
    return ARM_MATH_SIZE_MISMATCH;
  }
  for (int i = 0; i < a->numRows; ++i) {
    for (int j = 0; j < b->numCols; ++j) {
      float32_t s = 0;
      for (int k = 0; k < a->numCols; ++k)
        s += a->pData[i * a->numCols + k] * b->pData[k * b->numCols + j];
      out->pData[i * out->numCols + j] = s;
    }
  }
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_scale_f32(const arm_matrix_instance_f32* a, float32_t scale,
                             arm_matrix_instance_f32* out) {
  if (a->numRows != out->numRows || a->numCols != out->numCols) return ARM_MATH_SIZE_MISMATCH;
  const int n = a->numRows * a->numCols;
  for (int i = 0; i < n; ++i) out->pData[i] = a->pData[i] * scale;
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_trans_f32(const arm_matrix_instance_f32* a, arm_matrix_instance_f32* out) {
  if (a->numRows != out->numCols || a->numCols != out->numRows) return ARM_MATH_SIZE_MISMATCH;
  for (int i = 0; i < a->numRows; ++i) {
    for (int j = 0; j < a->numCols; ++j) {
      out->pData[j * out->numCols + i] = a->pData[i * a->numCols + j];
    }
  }
  return ARM_MATH_SUCCESS;
}

arm_status arm_mat_inverse_f32(const arm_matrix_instance_f32* src, arm_matrix_instance_f32* out) {
  const int n = src->numRows;
  if (src->numCols != n || out->numRows != n || out->numCols != n) return ARM_MATH_SIZE_MISMATCH;
  float32_t* a = src->pData;
  float32_t* b = out->pData;
  for (int i = 0; i < n * n; ++i) b[i] = (i / n == i % n) ? 1.0f : 0.0f;
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r) {
      if (std::fabs(a[r * n + col]) > std::fabs(a[pivot * n + col])) pivot = r;
    }
    if (a[pivot * n + col] == 0.0f) return ARM_MATH_SINGULAR;
    if (pivot != col) {
      for (int k = 0; k < n; ++k) {
        std::swap(a[pivot * n + k], a[col * n + k]);
        std::swap(b[pivot * n + k], b[col * n + k]);
      }
    }
    const float32_t inv = 1.0f / a[col * n + col];
    for (int k = 0; k < n; ++k) {
      a[col * n + k] *= inv;
      b[col * n + k] *= inv;
    }
    for (int r = 0; r < n; ++r) {
      if (r == col) continue;
      const float32_t f = a[r * n + col];
      if (f == 0.0f) continue;
      for (int k = 0; k < n; ++k) {
        a[r * n + k] -= f * a[col * n + k];
        b[r * n + k] -= f * b[col * n + k];
      }
    }
  }
  return ARM_MATH_SUCCESS;
}

}  // extern "C"
