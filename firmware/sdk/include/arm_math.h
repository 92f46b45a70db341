/* The subset of CMSIS-DSP (arm_math.h) that Crazyflie controllers and estimators use,
 * written anew for the host: float32 scalars and row-major matrix instances. */
#ifndef CRAZYSIM_ARM_MATH_H_
#define CRAZYSIM_ARM_MATH_H_

#include <math.h>
#include <stdint.h>

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef float float32_t;
typedef double float64_t;

typedef enum {
  ARM_MATH_SUCCESS = 0,
  ARM_MATH_ARGUMENT_ERROR = -1,
  ARM_MATH_LENGTH_ERROR = -2,
  ARM_MATH_SIZE_MISMATCH = -3,
  ARM_MATH_NANINF = -4,
  ARM_MATH_SINGULAR = -5,
  ARM_MATH_TEST_FAILURE = -6,
} arm_status;

#define PI 3.14159265358979f

typedef struct {
  uint16_t numRows;
  uint16_t numCols;
  float32_t *pData; /* numRows * numCols values, row by row */
} arm_matrix_instance_f32;

/* CMSIS-DSP's fast sine and cosine (x in rad), not libm's: the 513-entry table of
 * sin(2 pi n / 512) as CMSIS prints it (8 decimals), read at x / 2 pi (+ 1/4 for the
 * cosine) reduced to [0, 1) and interpolated linearly. Off sinf by up to about 2e-5. */
float32_t arm_sin_f32(float32_t x);
float32_t arm_cos_f32(float32_t x);
/* *out = sqrt(in); a negative input gives 0 and ARM_MATH_ARGUMENT_ERROR. */
static inline arm_status arm_sqrt_f32(float32_t in, float32_t *out) {
  if (in >= 0.0f) {
    *out = sqrtf(in);
    return ARM_MATH_SUCCESS;
  }
  *out = 0.0f;
  return ARM_MATH_ARGUMENT_ERROR;
}

void arm_mat_init_f32(arm_matrix_instance_f32 *S, uint16_t nRows, uint16_t nColumns,
                      float32_t *pData);
arm_status arm_mat_add_f32(const arm_matrix_instance_f32 *pSrcA,
                           const arm_matrix_instance_f32 *pSrcB, arm_matrix_instance_f32 *pDst);
arm_status arm_mat_sub_f32(const arm_matrix_instance_f32 *pSrcA,
                           const arm_matrix_instance_f32 *pSrcB, arm_matrix_instance_f32 *pDst);
arm_status arm_mat_mult_f32(const arm_matrix_instance_f32 *pSrcA,
                            const arm_matrix_instance_f32 *pSrcB, arm_matrix_instance_f32 *pDst);
arm_status arm_mat_scale_f32(const arm_matrix_instance_f32 *pSrc, float32_t scale,
                             arm_matrix_instance_f32 *pDst);
arm_status arm_mat_trans_f32(const arm_matrix_instance_f32 *pSrc, arm_matrix_instance_f32 *pDst);
/* Gauss-Jordan with partial pivoting; pSrc is overwritten as in CMSIS. */
arm_status arm_mat_inverse_f32(const arm_matrix_instance_f32 *pSrc, arm_matrix_instance_f32 *pDst);

CRAZYSIM_EXTERN_C_END

#ifdef CRAZYSIM_FIRMWARE
#include "crazysim_fw_arm_math.h" /* the vector functions the firmware uses beyond apps */
#endif

#endif /* CRAZYSIM_ARM_MATH_H_ */
