// The Kalman estimator task (estimator_kalman.c): IMU samples averaged between 100 Hz
// predictions, process noise every tick, queued measurements (position, pose, ToF, flow,
// height), then finalize and externalize. Resets itself when the state leaves bounds.
#pragma once

#include "firmware/estimator/estimator.h"
#include "firmware/estimator/kalman_core.h"
#include "firmware/stats_counter.h"

namespace crazysim::fw {

class Registry;

class EstimatorKalman final : public Estimator {
 public:
  void init() override;
  bool test() override { return true; }
  void update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue, bool flying,
              std::uint32_t tick) override;
  const char* name() const override { return "Kalman"; }
  void register_params(Registry& r);
  // The task's rate logs (kalman.rtUpdate, rtPred, rtFinal) take a new rate when read
  // (Stack::update_rate_logs), whichever estimator runs: a stopped filter's fall to 0.
  void update_rates(std::uint32_t now_ms) {
    update_counter_.update(now_ms);
    prediction_counter_.update(now_ms);
    finalize_counter_.update(now_ms);
  }

  KalmanCoreParams params;
  KalmanCore core;
  std::uint8_t resetEstimation = 0;  // kalman.resetEstimation: write 1 to reset
  float maxPos = 100.0f;  // kalman.maxPos (m): a larger estimate resets the filter; <= 0: off
  float maxVel = 10.0f;   // kalman.maxVel (m/s), likewise
  std::uint8_t quadIsFlying = 0;

 private:
  void log_state();
  bool initialised_ = false;
  std::uint32_t next_prediction_ms_ = 0;
  Axis3f acc_sum_, gyro_sum_;
  int n_samples_ = 0;
  Axis3f acc_latest_g_;
  // Task runs, predictions, and finalizes that had something to do, as rates over 1 s.
  RateCounter update_counter_{1000}, prediction_counter_{1000}, finalize_counter_{1000};
  // Logged copies.
  float var_[kcDim] = {};
  float q_log_[4] = {1, 0, 0, 0};
  float s_log_[kcDim] = {};
};

}  // namespace crazysim::fw
