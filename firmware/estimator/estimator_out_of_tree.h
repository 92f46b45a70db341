// The out-of-tree estimator (CONFIG_ESTIMATOR_OOT): an app's estimatorOutOfTreeInit/Test/
// estimatorOutOfTree in the estimator table. As in the real firmware, it reads its inputs
// through estimatorDequeue: each tick's IMU sample (the sensors task enqueues the gyroscope
// and the accelerometer every sample, the barometer when it has a new reading), then the
// measurements the radio or an app queued (motion capture, flow, ToF...).
#pragma once

#include <cstdint>

#include "firmware/estimator/estimator.h"

namespace crazysim::fw {

struct OutOfTreeEstimator {
  void (*init)(void* context) = nullptr;
  bool (*test)(void* context) = nullptr;
  void (*update)(void* context, state_t* state, std::uint32_t tick) = nullptr;
  void* context = nullptr;
  const char* name = "OutOfTree";
};

class EstimatorOutOfTree final : public Estimator {
 public:
  // What estimatorDequeue hands out next.
  struct Input {
    enum class Kind { Gyroscope, Acceleration, Barometer, Queued } kind = Kind::Queued;
    Axis3f gyro_dps{};     // Gyroscope: deg/s, body frame
    Axis3f acc_g{};        // Acceleration: g, body frame
    float baro_asl_m = 0;  // Barometer: m above sea level
    Measurement queued;    // Queued: as the radio or an app enqueued it
  };

  void install(const OutOfTreeEstimator& e) { e_ = e; }
  bool installed() const { return e_.update != nullptr; }

  void init() override {
    if (e_.init) e_.init(e_.context);
  }
  bool test() override { return e_.test ? e_.test(e_.context) : installed(); }
  void update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue, bool flying,
              std::uint32_t tick) override;
  const char* name() const override { return e_.name; }

  // estimatorDequeue during the app's update: false once this tick's inputs are drained
  // (and always outside the update).
  bool dequeue(Input* out);
  // The barometer's reading is new this tick (set by the stack before the update).
  void set_baro_fresh(bool fresh) { baro_fresh_ = fresh; }

 private:
  OutOfTreeEstimator e_;
  const sensorData_t* sensors_ = nullptr;  // during update only
  MeasurementQueue* queue_ = nullptr;
  int imu_given_ = 0;  // 0: gyroscope next, 1: accelerometer, 2: barometer, 3: the queue
  bool baro_fresh_ = false;
};

}  // namespace crazysim::fw
