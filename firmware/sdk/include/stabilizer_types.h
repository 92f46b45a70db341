/* The data of one stabilizer tick (stabilizer_types.h). Field for field the layout of
 * crazysim's firmware (firmware/stabilizer_types.h): the pointers an out-of-tree controller
 * receives are the simulated firmware's own structs. Units as on the Crazyflie. */
#ifndef __STABILIZER_TYPES_H__
#define __STABILIZER_TYPES_H__

#include <stdbool.h>
#include <stdint.h>

#include "crazysim_sdk.h"
#include "imu_types.h"

/* How many times the 1 kHz stabilizer loop has run. */
typedef uint32_t stabilizerStep_t;

typedef struct attitude_s {
  uint32_t timestamp; /* ms */
  float roll;
  float pitch;
  float yaw;
} attitude_t;

#define vec3d_size 3
typedef float vec3d[vec3d_size];
typedef float mat3d[vec3d_size][vec3d_size];

struct vec3_s {
  uint32_t timestamp; /* ms */
  float x;
  float y;
  float z;
};

typedef struct vec3_s vector_t;
typedef struct vec3_s point_t;    /* m */
typedef struct vec3_s velocity_t; /* m/s */
typedef struct vec3_s acc_t;      /* m/s^2 in setpoints, g in the state */
typedef struct vec3_s jerk_t;     /* m/s^3 */

typedef struct quaternion_s {
  union {
    struct {
      float q0, q1, q2, q3;
    };
    struct {
      float x, y, z, w;
    };
  };
} quaternion_t;

typedef enum {
  MeasurementSourceLocationService = 0,
  MeasurementSourceLighthouse = 1,
} measurementSource_t;

typedef struct tdoaMeasurement_s {
  union {
    point_t anchorPositions[2];
    struct {
      point_t anchorPositionA;
      point_t anchorPositionB;
    };
  };
  union {
    uint8_t anchorIds[2];
    struct {
      uint8_t anchorIdA;
      uint8_t anchorIdB;
    };
  };
  float distanceDiff;
  float stdDev;
} tdoaMeasurement_t;

typedef struct baro_s {
  float pressure;    /* mbar */
  float temperature; /* degrees Celsius */
  float asl;         /* m above sea level */
} baro_t;

typedef struct positionMeasurement_s {
  union {
    struct {
      float x, y, z;
    };
    float pos[3];
  };
  float stdDev;
  measurementSource_t source;
} positionMeasurement_t;

typedef struct poseMeasurement_s {
  union {
    struct {
      float x, y, z;
    };
    float pos[3];
  };
  quaternion_t quat;
  float stdDevPos;
  float stdDevQuat;
} poseMeasurement_t;

typedef struct distanceMeasurement_s {
  union {
    struct {
      float x, y, z;
    };
    float pos[3];
  };
  uint8_t anchorId;
  float distance;
  float stdDev;
} distanceMeasurement_t;

typedef struct zDistance_s {
  uint32_t timestamp;
  float distance; /* m */
} zDistance_t;

typedef struct sensorData_s {
  Axis3f acc;  /* g, body frame */
  Axis3f gyro; /* deg/s, body frame */
  Axis3f mag;  /* gauss */
  baro_t baro;
  uint64_t interruptTimestamp; /* us */
} sensorData_t;

typedef struct state_s {
  attitude_t attitude; /* deg; pitch has the legacy sign (positive = nose up) */
  quaternion_t attitudeQuaternion;
  point_t position;    /* m, world frame */
  velocity_t velocity; /* m/s, world frame */
  acc_t acc;           /* g, world frame, without gravity */
} state_t;

#define STABILIZER_NR_OF_MOTORS 4

typedef CRAZYSIM_ENUM_U8(control_mode_e){
    controlModeLegacy = 0,      /* int16 roll, pitch, yaw and a float thrust (PWM counts) */
    controlModeForceTorque = 1, /* thrustSi (N) and torque (N m) */
    controlModeForce = 2,       /* normalizedForces, 0..1 per motor */
} control_mode_t;

typedef struct control_s {
  union {
    struct {
      int16_t roll;
      int16_t pitch;
      int16_t yaw;
      float thrust;
    };
    struct {
      float thrustSi; /* N */
      union {         /* N m */
        float torque[3];
        struct {
          float torqueX, torqueY, torqueZ;
        };
      };
    };
    float normalizedForces[STABILIZER_NR_OF_MOTORS];
  };
  control_mode_t controlMode;
} control_t;

typedef union {
  int32_t list[STABILIZER_NR_OF_MOTORS];
  struct {
    int32_t m1, m2, m3, m4;
  } motors;
} motors_thrust_uncapped_t;

typedef union {
  uint16_t list[STABILIZER_NR_OF_MOTORS];
  struct {
    uint16_t m1, m2, m3, m4; /* PWM ratio */
  } motors;
} motors_thrust_pwm_t;

typedef CRAZYSIM_ENUM_U8(mode_e){
    modeDisable = 0,
    modeAbs,
    modeVelocity,
} stab_mode_t;

typedef struct {
  stab_mode_t x;
  stab_mode_t y;
  stab_mode_t z;
  stab_mode_t roll;
  stab_mode_t pitch;
  stab_mode_t yaw;
  stab_mode_t quat;
} setpoint_mode_t;

typedef struct setpoint_s {
  uint32_t timestamp;      /* ms */
  attitude_t attitude;     /* deg */
  attitude_t attitudeRate; /* deg/s */
  quaternion_t attitudeQuaternion;
  float thrust;        /* PWM counts */
  point_t position;    /* m */
  velocity_t velocity; /* m/s */
  acc_t acceleration;  /* m/s^2 */
  jerk_t jerk;         /* m/s^3 */
  bool velocity_body;  /* velocity in the yaw-aligned body frame */
  setpoint_mode_t mode;
} setpoint_t;

typedef struct estimate_s {
  uint32_t timestamp;
  point_t position;
} estimate_t;

typedef struct setpointZ_s {
  float z;
  bool isUpdate;
} setpointZ_t;

typedef struct flowMeasurement_s {
  uint32_t timestamp;
  union {
    struct {
      float dpixelx; /* accumulated pixel counts */
      float dpixely;
    };
    float dpixel[2];
  };
  float stdDevX;
  float stdDevY;
  float dt; /* s the counts cover */
} flowMeasurement_t;

typedef struct tofMeasurement_s {
  uint32_t timestamp;
  float distance; /* m */
  float stdDev;
} tofMeasurement_t;

typedef struct heightMeasurement_s {
  uint32_t timestamp;
  float height; /* m */
  float stdDev;
} heightMeasurement_t;

typedef struct {
  uint32_t timestamp;
  float yawError;
  float stdDev;
} yawErrorMeasurement_t;

typedef struct {
  Axis3f gyro; /* deg/s */
} gyroscopeMeasurement_t;

typedef struct {
  Axis3f acc; /* g */
} accelerationMeasurement_t;

typedef struct {
  baro_t baro;
} barometerMeasurement_t;

/* Rates for RATE_DO_EXECUTE; use only these. */
#define RATE_1000_HZ 1000
#define RATE_500_HZ 500
#define RATE_250_HZ 250
#define RATE_100_HZ 100
#define RATE_50_HZ 50
#define RATE_25_HZ 25

#define RATE_MAIN_LOOP RATE_1000_HZ
#define ATTITUDE_RATE RATE_500_HZ
#define POSITION_RATE RATE_100_HZ
#define RATE_HL_COMMANDER RATE_100_HZ
#define RATE_SUPERVISOR RATE_25_HZ

/* True on the ticks where a task running at RATE_HZ is due. */
#define RATE_DO_EXECUTE(RATE_HZ, TICK) (((TICK) % (RATE_MAIN_LOOP / (RATE_HZ))) == 0)

#endif /* __STABILIZER_TYPES_H__ */
