#include "firmware/estimator/estimator_kalman.h"

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr std::uint32_t kPredictionPeriodMs = 1000 / kRate100Hz;
}

void EstimatorKalman::init() {
  initialised_ = false;
  n_samples_ = 0;
  acc_sum_ = gyro_sum_ = Axis3f{};
}

void EstimatorKalman::update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue,
                             bool flying, std::uint32_t tick) {
  const std::uint32_t now_ms = tick - 1;
  if (!initialised_ || resetEstimation) {
    core.init(params, now_ms);
    next_prediction_ms_ = now_ms + kPredictionPeriodMs;
    n_samples_ = 0;
    acc_sum_ = gyro_sum_ = Axis3f{};
    resetEstimation = 0;
    initialised_ = true;
  }
  quadIsFlying = flying ? 1 : 0;

  // Sub-sample the IMU: acc to m/s^2, gyro to rad/s, averaged until the prediction.
  acc_sum_.x += sensors.acc.x, acc_sum_.y += sensors.acc.y, acc_sum_.z += sensors.acc.z;
  gyro_sum_.x += sensors.gyro.x, gyro_sum_.y += sensors.gyro.y, gyro_sum_.z += sensors.gyro.z;
  ++n_samples_;
  acc_latest_g_ = sensors.acc;

  if (now_ms >= next_prediction_ms_) {
    const float ka = kGravity / static_cast<float>(n_samples_);
    const float kg = radians(1.0f) / static_cast<float>(n_samples_);
    const Axis3f acc{acc_sum_.x * ka, acc_sum_.y * ka, acc_sum_.z * ka};
    const Axis3f gyro{gyro_sum_.x * kg, gyro_sum_.y * kg, gyro_sum_.z * kg};
    core.predict(acc, gyro, now_ms, flying);
    acc_sum_ = gyro_sum_ = Axis3f{};
    n_samples_ = 0;
    next_prediction_ms_ = now_ms + kPredictionPeriodMs;
    prediction_counter_.event();
    if (!core.state_within_bounds(maxPos, maxVel)) resetEstimation = 1;  // reset on the next tick
  }

  core.add_process_noise(params, now_ms);

  Measurement m;
  while (queue.pop(&m)) {
    switch (m.type) {
      case MeasurementType::Position:
        core.update_with_position(m.pos, m.std_dev);
        break;
      case MeasurementType::Pose:
        core.update_with_pose(m.pos, m.quat, m.std_dev, m.std_dev_quat);
        break;
      case MeasurementType::Tof:
        core.update_with_tof(m.distance, m.std_dev);
        break;
      case MeasurementType::Flow:
        core.update_with_flow(m.dpixel_x, m.dpixel_y, m.dt, m.std_dev_flow, sensors.gyro);
        break;
      case MeasurementType::Height:
        core.update_with_height(m.distance, m.std_dev);
        break;
      default:
        break;
    }
  }

  if (core.isUpdated) finalize_counter_.event();  // kalmanCoreFinalize's answer
  core.finalize();
  core.externalize(state, acc_latest_g_, now_ms);
  log_state();
  update_counter_.event();
}

void EstimatorKalman::log_state() {
  for (int i = 0; i < kcDim; ++i) {
    var_[i] = core.P[i][i];
    s_log_[i] = core.S[i];
  }
  for (int i = 0; i < 4; ++i) q_log_[i] = core.q[i];
}

void EstimatorKalman::register_params(Registry& r) {
  const char* g = "kalman";
  r.param_u8(g, "resetEstimation", &resetEstimation, kParamCore);
  r.param_float(g, "maxPos", &maxPos, kParamCore);  // kalman_supervisor.c
  r.param_float(g, "maxVel", &maxVel, kParamCore);
  r.param_float(g, "pNAcc_xy", &params.procNoiseAcc_xy, kParamCore | kParamPersistent);
  r.param_float(g, "pNAcc_z", &params.procNoiseAcc_z, kParamCore | kParamPersistent);
  r.param_float(g, "pNVel", &params.procNoiseVel, kParamCore | kParamPersistent);
  r.param_float(g, "pNPos", &params.procNoisePos, kParamCore | kParamPersistent);
  r.param_float(g, "pNAtt", &params.procNoiseAtt, kParamCore | kParamPersistent);
  r.param_float(g, "mNBaro", &params.measNoiseBaro, kParamCore | kParamPersistent);
  r.param_float(g, "mNGyro_rollpitch", &params.measNoiseGyro_rollpitch,
                kParamCore | kParamPersistent);
  r.param_float(g, "mNGyro_yaw", &params.measNoiseGyro_yaw, kParamCore | kParamPersistent);
  r.param_float(g, "initialX", &params.initialX, kParamCore);
  r.param_float(g, "initialY", &params.initialY, kParamCore);
  r.param_float(g, "initialZ", &params.initialZ, kParamCore);
  r.param_float(g, "initialYaw", &params.initialYaw, kParamCore);

  r.log_float(g, "stateX", &s_log_[kcX]);
  r.log_float(g, "stateY", &s_log_[kcY]);
  r.log_float(g, "stateZ", &s_log_[kcZ]);
  r.log_float(g, "statePX", &s_log_[kcPX]);
  r.log_float(g, "statePY", &s_log_[kcPY]);
  r.log_float(g, "statePZ", &s_log_[kcPZ]);
  r.log_float(g, "stateD0", &s_log_[kcD0]);
  r.log_float(g, "stateD1", &s_log_[kcD1]);
  r.log_float(g, "stateD2", &s_log_[kcD2]);
  r.log_float(g, "varX", &var_[kcX]);
  r.log_float(g, "varY", &var_[kcY]);
  r.log_float(g, "varZ", &var_[kcZ]);
  r.log_float(g, "varPX", &var_[kcPX]);
  r.log_float(g, "varPY", &var_[kcPY]);
  r.log_float(g, "varPZ", &var_[kcPZ]);
  r.log_float(g, "varD0", &var_[kcD0]);
  r.log_float(g, "varD1", &var_[kcD1]);
  r.log_float(g, "varD2", &var_[kcD2]);
  r.log_float(g, "q0", &q_log_[0]);
  r.log_float(g, "q1", &q_log_[1]);
  r.log_float(g, "q2", &q_log_[2]);
  r.log_float(g, "q3", &q_log_[3]);
  r.log_float(g, "rtUpdate", update_counter_.rate_ptr())
      .describe("1/s", "Kalman task runs per second (over 1 s)");
  r.log_float(g, "rtPred", prediction_counter_.rate_ptr())
      .describe("1/s", "Kalman predictions per second (over 1 s)");
  r.log_float(g, "rtFinal", finalize_counter_.rate_ptr())
      .describe("1/s", "Kalman finalizes (after a prediction or measurement) per second");

  g = "kalman_pred";
  r.log_float(g, "predNX", &core.predictedNX)
      .describe("px", "Flow the Kalman filter predicted for the last flow sample, x");
  r.log_float(g, "predNY", &core.predictedNY)
      .describe("px", "Flow the Kalman filter predicted for the last flow sample, y");
  r.log_float(g, "measNX", &core.measuredNX)
      .describe("px", "Flow the deck measured in the last flow sample, x");
  r.log_float(g, "measNY", &core.measuredNY)
      .describe("px", "Flow the deck measured in the last flow sample, y");
}

}  // namespace crazysim::fw
