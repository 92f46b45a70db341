// arm_math.h's matrix functions, written anew (row-major float matrices, the CMSIS-DSP
// size checks and return codes).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "arm_math.h"

namespace {

// CMSIS's sinTable_f32: sin(2 pi n / 512), n = 0..512, with the 8 decimals its source
// prints (so strtof of that text, as a compiler reads the literal).
const float* sin_table() {
  static const std::array<float, 513> table = [] {
    std::array<float, 513> t{};
    for (int n = 0; n <= 512; ++n) {
      char text[32];
      std::snprintf(text, sizeof text, "%.8f", std::sin(2.0 * 3.14159265358979 * n / 512));
      t[n] = std::strtof(text, nullptr);
    }
    return t;
  }();
  return table.data();
}

// The table read at `in` (the angle over 2 pi, plus 1/4 for the cosine), `negative` as
// CMSIS decides the floor's correction (the sine tests x, the cosine the scaled value).
float32_t fast_trig(float32_t in, bool negative) {
  std::int32_t n = static_cast<std::int32_t>(in);
  if (negative) --n;
  in = in - static_cast<float32_t>(n);
  float32_t findex = 512.0f * in;
  std::uint16_t index = static_cast<std::uint16_t>(findex);
  if (index >= 512) {  // in == 1: the next turn's 0
    index = 0;
    findex -= 512.0f;
  }
  const float32_t fract = findex - static_cast<float32_t>(index);
  const float* t = sin_table();
  return (1.0f - fract) * t[index] + fract * t[index + 1];
}

}  // namespace

extern "C" {

float32_t arm_sin_f32(float32_t x) { return fast_trig(x * 0.159154943092f, x < 0.0f); }

float32_t arm_cos_f32(float32_t x) {
  const float32_t in = x * 0.159154943092f + 0.25f;
  return fast_trig(in, in < 0.0f);
}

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
