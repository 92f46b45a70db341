#include "firmware/estimator/estimator_out_of_tree.h"

namespace crazysim::fw {

void EstimatorOutOfTree::update(state_t* state, const sensorData_t& sensors,
                                MeasurementQueue& queue, bool /*flying*/, std::uint32_t tick) {
  if (!e_.update) return;
  sensors_ = &sensors;
  queue_ = &queue;
  imu_given_ = 0;
  e_.update(e_.context, state, tick);
  sensors_ = nullptr;
  queue_ = nullptr;
}

bool EstimatorOutOfTree::dequeue(Input* out) {
  if (sensors_ == nullptr || out == nullptr) return false;
  if (imu_given_ == 0) {
    imu_given_ = 1;
    out->kind = Input::Kind::Gyroscope;
    out->gyro_dps = sensors_->gyro;
    return true;
  }
  if (imu_given_ == 1) {
    imu_given_ = 2;
    out->kind = Input::Kind::Acceleration;
    out->acc_g = sensors_->acc;
    return true;
  }
  if (imu_given_ == 2) {
    imu_given_ = 3;
    if (baro_fresh_) {
      out->kind = Input::Kind::Barometer;
      out->baro_asl_m = sensors_->baro.asl;
      return true;
    }
  }
  out->kind = Input::Kind::Queued;
  return queue_->pop(&out->queued);
}

}  // namespace crazysim::fw
