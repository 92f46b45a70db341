// STAND-IN, not a real estimator: "perfect positioning". It copies the true pose the
// runtime hands in (Crazyflie::set_true_pose) into state_t, in the firmware's units.
// The walking skeleton flies on it; the real complementary and Kalman estimators
// replace it (the real complementary one ignores external positions).
#pragma once

#include "firmware/estimator/estimator.h"

namespace crazysim::fw {

struct TruePoseSample {
  float pos_m[3] = {0, 0, 0};
  float vel_mps[3] = {0, 0, 0};
  float quat[4] = {0, 0, 0, 1};  // x, y, z, w
};

class EstimatorTruePose final : public Estimator {
 public:
  void init() override {}
  bool test() override { return true; }
  void update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue, bool flying,
              std::uint32_t tick) override;
  const char* name() const override { return "TruePose(stand-in)"; }

  void set_pose(const TruePoseSample& pose) { pose_ = pose; }

 private:
  TruePoseSample pose_;
};

}  // namespace crazysim::fw
