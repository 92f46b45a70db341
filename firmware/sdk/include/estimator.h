/* State estimators (estimator.h): the values of `stabilizer.estimator`, the measurement
 * queue and the out-of-tree estimator's entry points (CONFIG_ESTIMATOR_OOT). crazysim's
 * firmware always has Kalman (2); the out-of-tree estimator is 4. */
#pragma once

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef enum {
  StateEstimatorTypeAutoSelect = 0,
  StateEstimatorTypeComplementary,
  StateEstimatorTypeKalman,
  StateEstimatorTypeUkf,
#ifdef CONFIG_ESTIMATOR_OOT
  StateEstimatorTypeOutOfTree,
#endif
  StateEstimatorType_COUNT,
} StateEstimatorType;

typedef enum {
  MeasurementTypeTDOA,
  MeasurementTypePosition,
  MeasurementTypePose,
  MeasurementTypeDistance,
  MeasurementTypeTOF,
  MeasurementTypeAbsoluteHeight,
  MeasurementTypeFlow,
  MeasurementTypeYawError,
  MeasurementTypeSweepAngle,
  MeasurementTypeGyroscope,
  MeasurementTypeAcceleration,
  MeasurementTypeBarometer,
} MeasurementType;

typedef struct {
  MeasurementType type;
  union {
    tdoaMeasurement_t tdoa;
    positionMeasurement_t position;
    poseMeasurement_t pose;
    distanceMeasurement_t distance;
    tofMeasurement_t tof;
    heightMeasurement_t height;
    flowMeasurement_t flow;
    yawErrorMeasurement_t yawError;
    gyroscopeMeasurement_t gyroscope;
    accelerationMeasurement_t acceleration;
    barometerMeasurement_t barometer;
  } data;
} measurement_t;

StateEstimatorType stateEstimatorGetType(void);
const char *stateEstimatorGetName(void);

/* Queues a measurement for the drone's estimator. */
void estimatorEnqueue(const measurement_t *measurement);

static inline void estimatorEnqueuePosition(const positionMeasurement_t *position) {
  measurement_t m;
  m.type = MeasurementTypePosition;
  m.data.position = *position;
  estimatorEnqueue(&m);
}
static inline void estimatorEnqueuePose(const poseMeasurement_t *pose) {
  measurement_t m;
  m.type = MeasurementTypePose;
  m.data.pose = *pose;
  estimatorEnqueue(&m);
}
static inline void estimatorEnqueueTOF(const tofMeasurement_t *tof) {
  measurement_t m;
  m.type = MeasurementTypeTOF;
  m.data.tof = *tof;
  estimatorEnqueue(&m);
}
static inline void estimatorEnqueueAbsoluteHeight(const heightMeasurement_t *height) {
  measurement_t m;
  m.type = MeasurementTypeAbsoluteHeight;
  m.data.height = *height;
  estimatorEnqueue(&m);
}
static inline void estimatorEnqueueFlow(const flowMeasurement_t *flow) {
  measurement_t m;
  m.type = MeasurementTypeFlow;
  m.data.flow = *flow;
  estimatorEnqueue(&m);
}
static inline void estimatorEnqueueYawError(const yawErrorMeasurement_t *yawError) {
  measurement_t m;
  m.type = MeasurementTypeYawError;
  m.data.yawError = *yawError;
  estimatorEnqueue(&m);
}

/* For an out-of-tree estimator: the next queued measurement (false when none). */
bool estimatorDequeue(measurement_t *measurement);

#ifdef CONFIG_ESTIMATOR_OOT
void estimatorOutOfTreeInit(void);
bool estimatorOutOfTreeTest(void);
void estimatorOutOfTree(state_t *state, const stabilizerStep_t stabilizerStep);
#endif

CRAZYSIM_EXTERN_C_END
