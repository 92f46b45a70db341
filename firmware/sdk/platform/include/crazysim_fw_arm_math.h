/* CMSIS-DSP: the vector functions the firmware calls beyond the apps' arm_math.h
 * (lighthouse_geometry.c). Declared so that a float argument is passed as a float, not
 * promoted as an undeclared call would; defined in platform/src/fw_dsp.c. */
#ifndef CRAZYSIM_FW_ARM_MATH_H
#define CRAZYSIM_FW_ARM_MATH_H

void arm_add_f32(const float32_t *pSrcA, const float32_t *pSrcB, float32_t *pDst,
                 uint32_t blockSize);
void arm_sub_f32(const float32_t *pSrcA, const float32_t *pSrcB, float32_t *pDst,
                 uint32_t blockSize);
void arm_scale_f32(const float32_t *pSrc, float32_t scale, float32_t *pDst, uint32_t blockSize);
void arm_dot_prod_f32(const float32_t *pSrcA, const float32_t *pSrcB, uint32_t blockSize,
                      float32_t *result);

#endif /* CRAZYSIM_FW_ARM_MATH_H */
