#include "firmware/estimator/estimator_ukf.h"

#include <cmath>

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr std::uint32_t kPredictionPeriodMs = 1000 / kRate100Hz;
constexpr float kDegToRad = kPi / 180.0f;
constexpr float kRadToDeg = 180.0f / kPi;

// Quaternions here are (w, x, y, z), as the real module stores them.
void dcm_of(const float* q, float d[3][3]) {  // world -> body
  const float q0 = q[0] * q[0], q1 = q[1] * q[1], q2 = q[2] * q[2], q3 = q[3] * q[3];
  d[0][0] = q0 + q1 - q2 - q3;
  d[0][1] = 2 * (q[1] * q[2] + q[0] * q[3]);
  d[0][2] = 2 * (q[1] * q[3] - q[0] * q[2]);
  d[1][0] = 2 * (q[1] * q[2] - q[0] * q[3]);
  d[1][1] = q0 - q1 + q2 - q3;
  d[1][2] = 2 * (q[2] * q[3] + q[0] * q[1]);
  d[2][0] = 2 * (q[1] * q[3] + q[0] * q[2]);
  d[2][1] = 2 * (q[2] * q[3] - q[0] * q[1]);
  d[2][2] = q0 - q1 - q2 + q3;
}

void transpose(const float a[3][3], float t[3][3]) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t[r][c] = a[c][r];
}

void quat_mult(const float* a, const float* b, float* r) {
  r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  r[1] = a[1] * b[0] + a[0] * b[1] - a[3] * b[2] + a[2] * b[3];
  r[2] = a[2] * b[0] + a[3] * b[1] + a[0] * b[2] - a[1] * b[3];
  r[3] = a[3] * b[0] - a[2] * b[1] + a[1] * b[2] + a[0] * b[3];
}

// A small rotation vector's quaternion by the series of cos(|a|/2) and sin(|a|/2)/|a|.
void quat_from_att(const float* a, float* q) {
  const float e2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  const float e4 = e2 * e2;
  const float scale = 0.5f - 0.02083333f * e2 + 0.0002604166f * e4;
  q[0] = 1.0f - 0.125f * e2 + 0.002604166f * e4;
  q[1] = scale * a[0];
  q[2] = scale * a[1];
  q[3] = scale * a[2];
}

void quat_to_euler(const float* q, float* e) {  // rad: roll, pitch (standard sign), yaw
  const float q0 = q[0] * q[0], q1 = q[1] * q[1], q2 = q[2] * q[2], q3 = q[3] * q[3];
  const float e11 = q0 + q1 - q2 - q3;
  const float e21 = 2 * (q[1] * q[2] + q[0] * q[3]);
  const float e31 = 2 * (q[1] * q[3] - q[0] * q[2]);
  const float e32 = 2 * (q[2] * q[3] + q[0] * q[1]);
  const float e33 = q0 - q1 - q2 + q3;
  e[0] = (e32 == 0 && e33 == 0) ? 0.0f : std::atan2(e32, e33);
  e[1] = std::asin(-e31);
  e[2] = (e21 == 0 && e11 == 0) ? 0.0f : std::atan2(e21, e11);
}
}  // namespace

EstimatorUkf::EstimatorUkf() { navigation_init(); }

void EstimatorUkf::init() {
  accAcc_[0] = accAcc_[1] = accAcc_[2] = 0;
  gyroAcc_[0] = gyroAcc_[1] = gyroAcc_[2] = 0;
  baroAcc_ = 0;
  accCount_ = gyroCount_ = baroCount_ = 0;
  navigation_init();
}

void EstimatorUkf::update_dcm() {
  dcm_of(&stateNav[6], dcm_);
  transpose(dcm_, dcmTp_);
}

void EstimatorUkf::init_state_and_covariance() {
  for (float& s : stateNav) s = 0.0f;
  stateNav[6] = 1.0f;  // level, facing +x
  for (int i = 0; i < kDim; ++i) {
    xEst[i] = 0.0f;
    for (int j = 0; j < kDim; ++j) covNavFilter[i][j] = 0.0f;
  }
  flowActive_ = true;
  const float pxy = stdDevInitialPosition_xy * stdDevInitialPosition_xy;
  covNavFilter[0][0] = covNavFilter[1][1] = pxy;
  covNavFilter[2][2] = stdDevInitialPosition_z * stdDevInitialPosition_z;
  for (int i = 3; i < 6; ++i) covNavFilter[i][i] = stdDevInitialVelocity * stdDevInitialVelocity;
  for (int i = 6; i < 9; ++i) covNavFilter[i][i] = stdDevInitialAtt * stdDevInitialAtt;
}

void EstimatorUkf::navigation_init() {
  init_state_and_covariance();
  update_dcm();
  // Simplex sigma points: with these weights their mean is 0 and their covariance I.
  const float weight1 = (1.0f - weight0) / (static_cast<float>(kDim) + 1.0f);
  weights_[0] = weight0;
  for (int j = 1; j < kSigma; ++j) weights_[j] = weight1;
  for (int i = 0; i < kDim; ++i)
    for (int j = 0; j < kSigma; ++j) sigmaPointsTempl_[i][j] = 0.0f;
  for (int i = 0; i < kDim; ++i) {
    const float fi = static_cast<float>(i);
    const float t = 1.0f / std::sqrt((fi + 1.0f) * (fi + 2.0f) * weight1);
    for (int j = 1; j < i + 2; ++j) sigmaPointsTempl_[i][j] = -t;
    sigmaPointsTempl_[i][i + 2] = t * (fi + 1.0f);
  }
}

void EstimatorUkf::update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue,
                          bool /*flying*/, std::uint32_t tick) {
  *state = out_;
  task(sensors, queue, tick - 1);
}

// The biases are the averages over the still samples since the reset (gravity is no bias:
// the drone stands level), the barometer's zero its average; the navigation state and the
// covariance restart (the sigma templates are kept).
void EstimatorUkf::end_bias_average(std::uint32_t now_ms) {
  const float na = static_cast<float>(accCount_), ng = static_cast<float>(gyroCount_);
  for (int k = 0; k < 3; ++k) {
    accBias_[k] = accAcc_[k] / na;
    omegaBias_[k] = gyroAcc_[k] / ng;
  }
  accBias_[2] -= 1.0f;
  baroAslBias_ = baroAcc_ / static_cast<float>(baroCount_);
  initializedNav = true;
  accAcc_[0] = accAcc_[1] = accAcc_[2] = 0;
  gyroAcc_[0] = gyroAcc_[1] = gyroAcc_[2] = 0;
  baroAcc_ = 0;
  accCount_ = gyroCount_ = baroCount_ = 0;
  init_state_and_covariance();
  lastPrediction_ = now_ms;
  // Deviation: the sigma points follow the restarted covariance at once. The real module
  // keeps those of the grown pre-average covariance until its next prediction (up to 9 ms
  // on), and a measurement in between (the test queues a ToF and a flow sample) then
  // drives a variance negative: the covariance turns NaN for good
  // (UkfFilter.SigmaPointsFollowTheCovarianceRestartedAfterTheBiasAverage shows it).
  if (recomputeSigmaAtInit) compute_sigma_points();
}

void EstimatorUkf::task(const sensorData_t& sensors, MeasurementQueue& queue,
                        std::uint32_t now_ms) {
  if (accCount_ > kNumberInitSteps && gyroCount_ > kNumberInitSteps && !initializedNav)
    end_bias_average(now_ms);

  if (resetNavigation) {  // ukf.resetEstimation (1 at boot)
    init();
    resetNavigation = 0;
    initializedNav = false;
    for (int k = 0; k < 3; ++k) accBias_[k] = omegaBias_[k] = 0;
    nanCounterFilter = 0;
  }

  if (now_ms >= nextPrediction_) {  // PREDICT_RATE, 100 Hz
    const float dt = static_cast<float>(now_ms - lastPrediction_) / 1000.0f;
    float acc[3] = {0, 0, kGravity};  // m/s^2
    float gyro[3] = {0, 0, 0};        // rad/s
    if (initializedNav && accCount_ > 0 && gyroCount_ > 0) {
      const float na = static_cast<float>(accCount_), ng = static_cast<float>(gyroCount_);
      for (int k = 0; k < 3; ++k) {
        gyro[k] = (gyroAcc_[k] / ng - omegaBias_[k]) * kDegToRad;
        acc[k] = (accAcc_[k] / na - accBias_[k]) * kGravity;
        accAcc_[k] = gyroAcc_[k] = 0;
      }
      accCount_ = gyroCount_ = 0;
      strapdown(acc, gyro, dt);
    }
    predict(acc, gyro, dt);
    for (int k = 0; k < 3; ++k) {
      accLog_[k] = acc[k];
      omega_[k] = gyro[k];
      gyroAverage_[k] = gyro[k];
    }
    lastPrediction_ = now_ms;
    predictionCounter_.event();
    nextPrediction_ = now_ms + kPredictionPeriodMs;
  }

  update_dcm();

  // The tick's IMU sample (the real sensors task queues it), then the queue.
  accAcc_[0] += sensors.acc.x, accAcc_[1] += sensors.acc.y, accAcc_[2] += sensors.acc.z;
  gyroAcc_[0] += sensors.gyro.x, gyroAcc_[1] += sensors.gyro.y, gyroAcc_[2] += sensors.gyro.z;
  ++accCount_;
  ++gyroCount_;
  update_queued_measurements(queue);
  // The real updateQueuedMeasurements never reports an update, so rtUpdate stays 0 there
  // too; rtBaro, rtFinal, rtApnd and rtRej have no events in the module at all.

  externalize(now_ms);
  // navFilter.procTimeFilter: the time from the previous pass's end to this one's (the
  // task's period, 1 ms while selected), in simulated time.
  procTime_ = taskRan_ ? static_cast<float>(now_ms - lastTaskMs_) / 1000.0f : 0.0f;
  lastTaskMs_ = now_ms;
  taskRan_ = true;
}

void EstimatorUkf::update_queued_measurements(MeasurementQueue& queue) {
  Measurement m;
  while (queue.pop(&m)) {
    if (m.type == MeasurementType::Barometer && !initializedNav) {
      baroAcc_ += m.distance;
      ++baroCount_;
    }
    if (!initializedNav) continue;
    float obs = 0, pyy = 0, pxy[kDim];
    switch (m.type) {
      case MeasurementType::Tof: {
        if (!(std::fabs(dcm_[2][2]) > 0.1f && dcm_[2][2] > 0.0f)) break;  // upside down
        const float d22 = dcm_[2][2];
        predict_output([&](const float* e) { return (stateNav[2] + e[2]) / d22; }, &obs, &pyy, pxy);
        const float innovation = m.distance < 0.03f ? 0.0f - obs : m.distance - obs;
        pyy += m.std_dev * m.std_dev;
        predDist_ = m.distance;  // the real module's names, swapped as it has them
        measDist_ = obs;
        innoCheckTof_ = innovation * innovation / pyy;
        if (innoCheckTof_ < qualGateTof) {
          ukf_update(pxy, pyy, innovation);
          flowActive_ = true;
        } else {
          flowActive_ = false;  // a ToF outlier also keeps the flow out until the next ToF
        }
        break;
      }
      case MeasurementType::Flow: {
        if (!flowActive_) break;
        // The PMW3901's model as the UKF has it: 30 pixels over 4.2 deg (counts, dt in s).
        const float thetapix = kDegToRad * 4.2f, npix = 30.0f, omega_factor = 1.25f;
        const float k = m.dt * npix / thetapix;
        for (int axis = 0; axis < 2; ++axis) {
          const float* row = dcm_[axis];
          const float d22 = dcm_[2][2];
          const float om =
              axis == 0 ? -omega_factor * gyroAverage_[1] : omega_factor * gyroAverage_[0];
          predict_output(
              [&](const float* e) {
                const float vb = row[0] * (stateNav[3] + e[3]) + row[1] * (stateNav[4] + e[4]) +
                                 row[2] * (stateNav[5] + e[5]);
                const float h = stateNav[2] < 0.1f ? 0.1f : stateNav[2] + e[2];
                return k * (vb / h * d22 + om);
              },
              &obs, &pyy, pxy);
          pyy += m.std_dev_flow * m.std_dev_flow;
          const float measured = axis == 0 ? m.dpixel_x : m.dpixel_y;
          (axis == 0 ? meas_NX_ : meas_NY_) = measured;
          (axis == 0 ? pred_NX_ : pred_NY_) = obs;
          ukf_update(pxy, pyy, measured - obs);
          if (axis == 0) compute_sigma_points();
        }
        break;
      }
      case MeasurementType::Barometer: {
        predict_output([&](const float* e) { return stateNav[2] + e[2]; }, &obs, &pyy, pxy);
        pyy += measNoiseBaro;
        const float innovation = (m.distance - baroAslBias_) - obs;
        if (innovation * innovation / pyy < qualGateBaro) ukf_update(pxy, pyy, innovation);
        break;
      }
      default:
        break;  // position and pose (motion capture) are not fused, as on the real one
    }
  }
}

void EstimatorUkf::externalize(std::uint32_t now_ms) {
  quat_to_euler(&stateNav[6], eulerOut_);
  for (float& e : eulerOut_) e *= kRadToDeg;
  out_.position.timestamp = out_.velocity.timestamp = out_.acc.timestamp = now_ms;
  out_.position.x = stateNav[0];
  out_.position.y = stateNav[1];
  out_.position.z = stateNav[2];
  out_.velocity.x = stateNav[3];
  out_.velocity.y = stateNav[4];
  out_.velocity.z = stateNav[5];
  // The last prediction's acceleration in the world frame, in g, gravity removed.
  float accw[3];
  for (int r = 0; r < 3; ++r)
    accw[r] = dcmTp_[r][0] * accLog_[0] + dcmTp_[r][1] * accLog_[1] + dcmTp_[r][2] * accLog_[2];
  out_.acc.x = accw[0] / kGravity;
  out_.acc.y = accw[1] / kGravity;
  out_.acc.z = (accw[2] - kGravity) / kGravity;
  out_.attitude.timestamp = now_ms;
  out_.attitude.roll = eulerOut_[0];
  out_.attitude.pitch = -eulerOut_[1];  // legacy sign
  out_.attitude.yaw = eulerOut_[2];
  out_.attitudeQuaternion.w = stateNav[6];
  out_.attitudeQuaternion.x = stateNav[7];
  out_.attitudeQuaternion.y = stateNav[8];
  out_.attitudeQuaternion.z = stateNav[9];
}

void EstimatorUkf::strapdown(const float acc[3], const float gyro[3], float dt) {
  update_dcm();
  float a[3];
  for (int r = 0; r < 3; ++r)
    a[r] = dcmTp_[r][0] * acc[0] + dcmTp_[r][1] * acc[1] + dcmTp_[r][2] * acc[2];
  a[2] -= kGravity;
  float next[kNav];
  for (int k = 0; k < 3; ++k) {
    next[k] = stateNav[k] + stateNav[3 + k] * dt + 0.5f * a[k] * dt * dt;
    next[3 + k] = stateNav[3 + k] + a[k] * dt;
  }
  const float delta[3] = {gyro[0] * dt, gyro[1] * dt, gyro[2] * dt};
  float dq[4], q[4];
  quat_from_att(delta, dq);
  quat_mult(&stateNav[6], dq, q);
  // As the real one: divided by the squared norm (|q| stays close to 1).
  const float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  for (int k = 0; k < 4; ++k) next[6 + k] = 1 / n2 * q[k];
  for (int k = 0; k < kNav; ++k) stateNav[k] = next[k];
}

void EstimatorUkf::predict(const float acc[3], const float gyro[3], float dt) {
  const float a[3] = {acc[0] * dt, acc[1] * dt, acc[2] * dt};
  const float w[3] = {gyro[0] * dt, gyro[1] * dt, gyro[2] * dt};
  float F[kDim][kDim] = {};
  // [I I dt 0; 0 I -Tbn [a dt]x; 0 0 I - [w dt]x].
  for (int i = 0; i < kDim; ++i) F[i][i] = 1.0f;
  for (int k = 0; k < 3; ++k) F[k][3 + k] = dt;
  for (int r = 0; r < 3; ++r) {
    const float* T = dcmTp_[r];
    F[3 + r][6] = -(T[1] * a[2] - T[2] * a[1]);
    F[3 + r][7] = -(-T[0] * a[2] + T[2] * a[0]);
    F[3 + r][8] = -(T[0] * a[1] - T[1] * a[0]);
  }
  F[6][7] = w[2];
  F[6][8] = -w[1];
  F[7][6] = -w[2];
  F[7][8] = w[0];
  F[8][6] = w[1];
  F[8][7] = -w[0];

  compute_sigma_points();
  float moved[kDim][kSigma];
  for (int j = 0; j < kSigma; ++j) {
    for (int i = 0; i < kDim; ++i) {
      float s = 0.0f;
      for (int k = 0; k < kDim; ++k) s += F[i][k] * sigmaPoints_[k][j];
      moved[i][j] = s;
    }
  }
  for (int i = 0; i < kDim; ++i)
    for (int j = 0; j < kSigma; ++j) sigmaPoints_[i][j] = moved[i][j];

  // The error state's mean is zero and the map linear, so the covariance is the weighted
  // sum of the points' outer products.
  float P[kDim][kDim] = {};
  for (int k = 0; k < kSigma; ++k)
    for (int i = 0; i < kDim; ++i)
      for (int j = 0; j < kDim; ++j)
        P[i][j] += weights_[k] * (sigmaPoints_[i][k] * sigmaPoints_[j][k]);

  // Process noise of a white acceleration (position-velocity blocks) and rate.
  const float dt2 = dt * dt, dt3 = dt2 * dt;
  P[0][0] += procA_h * dt3 * 0.33f;
  P[1][1] += procA_h * dt3 * 0.33f;
  P[2][2] += procA_z * dt3 * 0.33f;
  P[0][3] += procA_h * dt2 * 0.5f;
  P[3][0] += procA_h * dt2 * 0.5f;
  P[1][4] += procA_h * dt2 * 0.5f;
  P[4][1] += procA_h * dt2 * 0.5f;
  P[2][5] += procA_z * dt2 * 0.5f;
  P[5][2] += procA_z * dt2 * 0.5f;
  P[3][3] += procA_h * dt;
  P[4][4] += procA_h * dt;
  P[5][5] += procA_z * dt;
  P[6][6] += procRate_h * dt;
  P[7][7] += procRate_h * dt;
  P[8][8] += procRate_z * dt;
  for (int i = 0; i < kDim; ++i)
    for (int j = 0; j < kDim; ++j) covNavFilter[i][j] = 0.5f * (P[i][j] + P[j][i]);
  compute_sigma_points();
}

void EstimatorUkf::compute_sigma_points() {
  // Cholesky factor L (lower) of the covariance, as the real one (no pivoting, no guard).
  float L[kDim][kDim] = {};
  for (int i = 0; i < kDim; ++i) {
    for (int j = 0; j < i + 1; ++j) {
      float s = 0.0f;
      for (int k = 0; k < j; ++k) s += L[i][k] * L[j][k];
      L[i][j] =
          i == j ? std::sqrt(covNavFilter[i][i] - s) : (1.0f / L[j][j] * (covNavFilter[i][j] - s));
    }
  }
  for (int j = 0; j < kSigma; ++j) {
    for (int i = 0; i < kDim; ++i) {
      float s = 0.0f;
      for (int k = 0; k < kDim; ++k) s += L[i][k] * sigmaPointsTempl_[k][j];
      sigmaPoints_[i][j] = s + xEst[i];
    }
  }
}

template <typename H>
void EstimatorUkf::predict_output(H h, float* mean, float* pyy, float pxy[kDim]) const {
  float y[kSigma];
  float e[kDim];
  float m = 0.0f;
  for (int j = 0; j < kSigma; ++j) {
    for (int i = 0; i < kDim; ++i) e[i] = sigmaPoints_[i][j];
    y[j] = h(e);
    m += weights_[j] * y[j];
  }
  float p = 0.0f;
  for (int i = 0; i < kDim; ++i) pxy[i] = 0.0f;
  for (int j = 0; j < kSigma; ++j) {
    const float d = y[j] - m;
    p += weights_[j] * d * d;
    for (int i = 0; i < kDim; ++i) pxy[i] += weights_[j] * (sigmaPoints_[i][j] - xEst[i]) * d;
  }
  *mean = m;
  *pyy = p;
}

void EstimatorUkf::ukf_update(const float pxy[kDim], float pyy, float innovation) {
  float K[kDim];
  for (int i = 0; i < kDim; ++i) {
    K[i] = pxy[i] / pyy;
    xEst[i] += K[i] * innovation;
  }
  float P[kDim][kDim];
  for (int i = 0; i < kDim; ++i)
    for (int j = 0; j < kDim; ++j) P[i][j] = covNavFilter[i][j] - K[i] * K[j] * pyy;
  for (int i = 0; i < kDim; ++i)
    for (int j = 0; j < kDim; ++j) covNavFilter[i][j] = 0.5f * P[i][j] + 0.5f * P[j][i];
  if (useNavigationFilter) reset_navigation_states();
}

void EstimatorUkf::reset_navigation_states() {
  bool nan = false;
  for (float x : xEst) nan = nan || std::isnan(x);
  if (nan) {
    for (float& x : xEst) x = 0.0f;
    ++nanCounterFilter;
    return;
  }
  for (int i = 0; i < 6; ++i) stateNav[i] += xEst[i];
  float dq[4], q[4];
  quat_from_att(&xEst[6], dq);
  quat_mult(&stateNav[6], dq, q);
  for (int k = 0; k < 4; ++k) stateNav[6 + k] = q[k];
  for (float& x : xEst) x = 0.0f;
  update_dcm();
  compute_sigma_points();
}

void EstimatorUkf::register_params(Registry& r) {
  const char* g = "ukf";
  r.param_u8(g, "resetEstimation", &resetNavigation)
      .describe(
          "",
          "Set to 1 to reset the UKF: a new bias average, the estimate back at 0 (clears itself)");
  r.param_u8(g, "useNavFilter", &useNavigationFilter)
      .describe("", "1: fold the error state into the navigation state after each update");
  r.param_float(g, "sigmaInitPos_xy", &stdDevInitialPosition_xy)
      .describe("m", "UKF initial standard deviation: horizontal position");
  r.param_float(g, "sigmaInitPos_z", &stdDevInitialPosition_z)
      .describe("m", "UKF initial standard deviation: height");
  r.param_float(g, "sigmaInitVel", &stdDevInitialVelocity)
      .describe("m/s", "UKF initial standard deviation: velocity");
  r.param_float(g, "sigmaInitAtt", &stdDevInitialAtt)
      .describe("rad", "UKF initial standard deviation: attitude");
  r.param_float(g, "procNoiseA_h", &procA_h)
      .describe("m^2/s^3", "UKF process noise: horizontal acceleration (variance density)");
  r.param_float(g, "procNoiseA_z", &procA_z)
      .describe("m^2/s^3", "UKF process noise: vertical acceleration (variance density)");
  r.param_float(g, "procNoiseVel_h", &procVel_h)
      .describe("m^2/s",
                "UKF process noise: horizontal velocity (registered, unused by the filter)");
  r.param_float(g, "procNoiseVel_z", &procVel_z)
      .describe("m^2/s", "UKF process noise: vertical velocity (registered, unused by the filter)");
  r.param_float(g, "procNoiseRate_h", &procRate_h)
      .describe("rad^2/s", "UKF process noise: roll and pitch rate (variance density)");
  r.param_float(g, "procNoiseRate_z", &procRate_z)
      .describe("rad^2/s", "UKF process noise: yaw rate (variance density)");
  r.param_float(g, "baroNoise", &measNoiseBaro).describe("m^2", "UKF barometer noise (variance)");
  r.param_float(g, "qualityGateTof", &qualGateTof)
      .describe("",
                "UKF ToF gate: larger squared innovation over its variance is an outlier (drops "
                "the flow too)");
  r.param_float(g, "qualityGateFlow", &qualGateFlow)
      .describe("", "UKF flow gate (registered; the filter does not gate the flow)");
  r.param_float(g, "qualityGateTdoa", &qualGateTdoa)
      .describe("", "UKF TDOA gate (registered; crazysim has no TDOA)");
  r.param_float(g, "qualityGateBaro", &qualGateBaro)
      .describe("",
                "UKF barometer gate: larger squared innovation over its variance is an outlier");
  r.param_float(g, "qualityGateSweep", &qualGateSweep)
      .describe("", "UKF Lighthouse sweep gate (registered; crazysim has no Lighthouse)");
  r.param_float(g, "ukfw0", &weight0)
      .describe("", "UKF weight of the centre sigma point (taken at reset)");

  g = "navFilter";
  r.log_float(g, "posX", &stateNav[0]).describe("m", "UKF position x");
  r.log_float(g, "posY", &stateNav[1]).describe("m", "UKF position y");
  r.log_float(g, "posZ", &stateNav[2]).describe("m", "UKF position z");
  r.log_float(g, "accX", &accLog_[0])
      .describe("m/s^2", "UKF bias-corrected acceleration x (body, last prediction)");
  r.log_float(g, "accY", &accLog_[1])
      .describe("m/s^2", "UKF bias-corrected acceleration y (body, last prediction)");
  r.log_float(g, "accZ", &accLog_[2])
      .describe("m/s^2", "UKF bias-corrected acceleration z (body, last prediction)");
  r.log_float(g, "omegaX", &omega_[0])
      .describe("rad/s", "UKF bias-corrected rate x (body, last prediction)");
  r.log_float(g, "omegaY", &omega_[1])
      .describe("rad/s", "UKF bias-corrected rate y (body, last prediction)");
  r.log_float(g, "omegaZ", &omega_[2])
      .describe("rad/s", "UKF bias-corrected rate z (body, last prediction)");
  r.log_float(g, "Phi", &eulerOut_[0]).describe("deg", "UKF roll");
  r.log_float(g, "Theta", &eulerOut_[1]).describe("deg", "UKF pitch (positive nose down)");
  r.log_float(g, "Psi", &eulerOut_[2]).describe("deg", "UKF yaw");
  r.log_float(g, "Px", &PxOut_)
      .describe("m^2", "UKF position variance x (never written by the module: 0)");
  r.log_float(g, "Pvx", &PvxOut_)
      .describe("m^2/s^2", "UKF velocity variance x (never written by the module: 0)");
  r.log_float(g, "Pattx", &PattxOut_)
      .describe("rad^2", "UKF attitude variance x (never written by the module: 0)");
  r.add_log(g, "nanCounter", VarType::Uint32, &nanCounterFilter)
      .describe("", "UKF updates dropped because the error state came out NaN (since reset)");
  r.log_float(g, "range", &rangeCF_)
      .describe("m", "UKF UWB range (never written by the module: 0)");
  r.log_float(g, "procTimeFilter", &procTime_)
      .describe("s", "UKF task period: from the previous pass's end to the last one's");
  r.add_log(g, "recAnchorId", VarType::Uint8, &receivedAnchor_)
      .describe("", "UKF last UWB anchor (never written by the module: 0)");

  g = "sensorFilter";
  r.log_float(g, "dxPx", &meas_NX_).describe("counts", "UKF flow x measured (last sample)");
  r.log_float(g, "dyPx", &meas_NY_).describe("counts", "UKF flow y measured (last sample)");
  r.log_float(g, "dxPxPred", &pred_NX_).describe("counts", "UKF flow x predicted (last sample)");
  r.log_float(g, "dyPxPred", &pred_NY_).describe("counts", "UKF flow y predicted (last sample)");
  r.log_float(g, "distPred", &predDist_)
      .describe("m", "UKF ToF: the measured range (the real name is swapped)");
  r.log_float(g, "distMeas", &measDist_)
      .describe("m", "UKF ToF: the predicted range (the real name is swapped)");
  r.log_float(g, "baroHeight", &baroOut_)
      .describe("m", "UKF barometer height (never written by the module: 0)");
  r.log_float(g, "innoChFlow_x", &innoCheckFlow_x_)
      .describe("", "UKF flow x gate value (never written by the module: 0)");
  r.log_float(g, "innoChFlow_y", &innoCheckFlow_y_)
      .describe("", "UKF flow y gate value (never written by the module: 0)");
  r.log_float(g, "innoChTof", &innoCheckTof_)
      .describe("", "UKF ToF squared innovation over its variance (last sample)");
  r.log_float(g, "distTWR", &distanceTWR_)
      .describe("m", "UKF UWB two-way range (never written by the module: 0)");

  // Rate counters (statsCnt): events per second over the last second.
  g = "ukf";
  r.log_float(g, "rtUpdate", updateCounter_.rate_ptr())
      .describe("1/s", "UKF update passes that report an update (the module never reports one: 0)");
  r.log_float(g, "rtPred", predictionCounter_.rate_ptr())
      .describe("1/s", "UKF predictions per second");
  r.log_float(g, "rtBaro", baroUpdateCounter_.rate_ptr())
      .describe("1/s", "UKF barometer updates counter (never counted: 0)");
  r.log_float(g, "rtFinal", finalizeCounter_.rate_ptr())
      .describe("1/s", "UKF finalize counter (never counted: 0)");
  r.log_float(g, "rtApnd", appendedCounter_.rate_ptr())
      .describe("1/s", "UKF queued-measurement counter (never counted: 0)");
  r.log_float(g, "rtRej", notAppendedCounter_.rate_ptr())
      .describe("1/s", "UKF rejected-measurement counter (never counted: 0)");
}

}  // namespace crazysim::fw
