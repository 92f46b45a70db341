// The complementary estimator (estimator_complementary.c): Mahony attitude at 250 Hz and
// the altitude estimate at 100 Hz. Like the real one it has no horizontal position: it
// reads gyro, accelerometer, barometer and ToF, and throws position measurements away.
#pragma once

#include "firmware/estimator/estimator.h"
#include "firmware/estimator/position_estimator_altitude.h"
#include "firmware/estimator/sensfusion6.h"

namespace crazysim::fw {

class Registry;

class EstimatorComplementary final : public Estimator {
 public:
  void init() override;
  bool test() override { return true; }
  void update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue, bool flying,
              std::uint32_t tick) override;
  const char* name() const override { return "Complementary"; }
  void register_params(Registry& r);

  Sensfusion6 sensfusion;
  PositionEstimatorAltitude altitude;

 private:
  float tof_m_ = 0;
  std::uint32_t tof_ms_ = 0;
  bool has_tof_ = false;
};

}  // namespace crazysim::fw
