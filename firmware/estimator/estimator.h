// The estimator seam, as the real firmware's estimator table: init / test / update / name.
#pragma once

#include <cstdint>

#include "firmware/estimator/measurements.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

// Values of `stabilizer.estimator`.
enum StateEstimatorType : std::uint8_t {
  StateEstimatorTypeAutoSelect = 0,
  StateEstimatorTypeComplementary,
  StateEstimatorTypeKalman,
  StateEstimatorTypeUkf,            // estimator_ukf.c (CONFIG_ESTIMATOR_UKF_ENABLE)
  StateEstimatorTypeOutOfTree = 4,  // CONFIG_ESTIMATOR_OOT
  StateEstimatorType_COUNT,
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual void init() = 0;
  virtual bool test() = 0;
  // One 1 kHz call with the tick's IMU sample and the queued measurements (which it
  // consumes); `flying` is the supervisor's view. Writes the estimate.
  virtual void update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue,
                      bool flying, std::uint32_t tick) = 0;
  virtual const char* name() const = 0;
};

}  // namespace crazysim::fw
