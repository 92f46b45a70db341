/* Three-axis vectors of the IMU drivers (imu_types.h). */
#ifndef IMU_TYPES_H_
#define IMU_TYPES_H_

#include <stdint.h>

typedef union {
  struct {
    int16_t x, y, z;
  };
  int16_t axis[3];
} Axis3i16;

typedef union {
  struct {
    int32_t x, y, z;
  };
  int32_t axis[3];
} Axis3i32;

typedef union {
  struct {
    int64_t x, y, z;
  };
  int64_t axis[3];
} Axis3i64;

typedef union {
  struct {
    float x, y, z;
  };
  float axis[3];
} Axis3f;

#endif /* IMU_TYPES_H_ */
