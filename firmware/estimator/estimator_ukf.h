// The error-state unscented Kalman filter (estimator_ukf.c, stabilizer.estimator = 3;
// Kefferpuetz and McGuire, FUSION 2022). A strapdown navigation state (position, velocity,
// attitude quaternion; z up) is propagated at 100 Hz from bias-corrected IMU averages; a
// 9-dimensional error state (position, velocity, attitude) is estimated with 11 simplex
// sigma points (weight ukf.ukfw0 on the centre one) and folded back into the navigation
// state after every update. It fuses the ToF range (gated, an outlier also keeps the flow
// out), the optical flow and the barometer (gated); the real one also fuses UWB TDOA and
// Lighthouse sweep angles, which crazysim has no sources for. Like the real one it has no
// position or pose update: motion capture does not reach it.
// At start (and after ukf.resetEstimation) it averages 1000 still IMU samples for its own
// biases and the barometer's zero: the drone must stand still for that second.
//
// Units are the firmware's: m, m/s, rad inside the filter; the IMU in g and deg/s; the
// logged Euler angles in deg.
//
// Deviations (firmware/README.md lists them): the sigma points are recomputed when the
// bias average ends (see task()); the flow model reads the last prediction's gyro average
// (the real one reads a stack variable that is only set on prediction ticks).
#pragma once

#include <cstdint>
#include <initializer_list>

#include "firmware/estimator/estimator.h"
#include "firmware/stats_counter.h"

namespace crazysim::fw {

class Registry;

class EstimatorUkf final : public Estimator {
 public:
  static constexpr int kDim = 9;   // DIM_FILTER: the error state
  static constexpr int kNav = 10;  // DIM_STRAPDOWN: x y z, vx vy vz, qw qx qy qz
  static constexpr int kSigma = kDim + 2;
  static constexpr std::uint32_t kNumberInitSteps = 1000;  // IMU samples of the bias average

  EstimatorUkf();
  void init() override;  // errorEstimatorUkfInit: on every switch to this estimator
  bool test() override { return true; }
  // The stabilizer's call: hands out the task's last state, then runs the task once (the
  // real task runs when the stabilizer signals it, so the estimate is one tick old).
  void update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue, bool flying,
              std::uint32_t tick) override;
  const char* name() const override { return "Error State UKF"; }
  void register_params(Registry& r);
  // The rate logs (ukf.rt*) take a new rate when read (Stack::update_rate_logs), whichever
  // estimator runs: a stopped filter's fall to 0, as statsCnt's.
  void update_rates(std::uint32_t now_ms) {
    for (RateCounter* c : {&updateCounter_, &predictionCounter_, &baroUpdateCounter_,
                           &finalizeCounter_, &appendedCounter_, &notAppendedCounter_})
      c->update(now_ms);
  }

  // ukf.* params, the real defaults.
  std::uint8_t resetNavigation = 1;  // ukf.resetEstimation: the task resets and clears it
  std::uint8_t useNavigationFilter = 1;
  float stdDevInitialPosition_xy = 50.0f;                  // m
  float stdDevInitialPosition_z = 1.0f;                    // m
  float stdDevInitialVelocity = 0.0001f;                   // m/s
  float stdDevInitialAtt = 0.01f;                          // rad
  float procA_h = 4.4755e-6f, procA_z = 3.4137e-5f;        // m^2/s^3
  float procVel_h = 0.0f, procVel_z = 0.0f;                // registered, unused (as the real)
  float procRate_h = 9.2495e-7f, procRate_z = 2.3124e-7f;  // rad^2/s
  float measNoiseBaro = 6.25f;                             // m^2
  // Gates on the innovation's square over its variance. Only the ToF and barometer gates
  // are applied (as the real one: flow is not gated; TDOA and sweeps have none here).
  float qualGateTof = 100.0f, qualGateFlow = 1000.63f, qualGateTdoa = 1000.63f;
  float qualGateBaro = 3.64f, qualGateSweep = 1000.63f;
  float weight0 = 0.6f;  // the centre sigma point's weight (read at reset)

  // The navigation state (world frame, z up) and the error filter.
  float stateNav[kNav] = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
  float covNavFilter[kDim][kDim] = {};
  float xEst[kDim] = {};
  bool initializedNav = false;
  std::uint32_t nanCounterFilter = 0;  // updates whose error state came out NaN (dropped)
  // The one deviation in the filter's order (task()): false restores the real module's,
  // whose first flow sample after the bias average can turn the covariance NaN (a test shows it).
  bool recomputeSigmaAtInit = true;

 private:
  void task(const sensorData_t& sensors, MeasurementQueue& queue, std::uint32_t now_ms);
  void navigation_init();
  void init_state_and_covariance();  // the strapdown state at rest, the initial covariance
  void end_bias_average(std::uint32_t now_ms);
  void strapdown(const float acc[3], const float gyro[3], float dt);
  void predict(const float acc[3], const float gyro[3], float dt);
  void update_queued_measurements(MeasurementQueue& queue);
  void compute_sigma_points();
  // One scalar measurement through the sigma points: `h` maps an error state to the
  // predicted output; gives the mean output, its variance and the cross covariance.
  template <typename H>
  void predict_output(H h, float* mean, float* pyy, float pxy[kDim]) const;
  void ukf_update(const float pxy[kDim], float pyy, float innovation);
  void reset_navigation_states();
  void update_dcm();
  void externalize(std::uint32_t now_ms);

  float sigmaPointsTempl_[kDim][kSigma] = {};
  float sigmaPoints_[kDim][kSigma] = {};
  float weights_[kSigma] = {};
  float dcm_[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // world -> body
  float dcmTp_[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  bool flowActive_ = true;
  float accAcc_[3] = {}, gyroAcc_[3] = {}, baroAcc_ = 0;  // g, deg/s, m
  std::uint32_t accCount_ = 0, gyroCount_ = 0, baroCount_ = 0;
  float accBias_[3] = {}, omegaBias_[3] = {}, baroAslBias_ = 0;  // g, deg/s, m
  std::uint32_t lastPrediction_ = 0, nextPrediction_ = 0;        // ms
  float gyroAverage_[3] = {};  // rad/s, the last prediction's (the flow model reads it)
  state_t out_{};              // the task's output, handed to the next stabilizer call
  std::uint32_t lastTaskMs_ = 0;
  bool taskRan_ = false;

  // Logged (navFilter.*, sensorFilter.*, ukf.rt*). The ones the real module never writes
  // (Px, Pvx, Pattx, range, recAnchorId, baroHeight, innoChFlow_*, distTWR) stay 0 as there.
  float accLog_[3] = {}, omega_[3] = {}, eulerOut_[3] = {};
  float PxOut_ = 0, PvxOut_ = 0, PattxOut_ = 0, rangeCF_ = 0, procTime_ = 0;
  std::uint8_t receivedAnchor_ = 0;
  float meas_NX_ = 0, meas_NY_ = 0, pred_NX_ = 0, pred_NY_ = 0, predDist_ = 0, measDist_ = 0;
  float baroOut_ = 0, innoCheckFlow_x_ = 0, innoCheckFlow_y_ = 0, innoCheckTof_ = 0;
  float distanceTWR_ = 0;
  // The module's own statsCnt counters, over 1 s. Only predictions are counted; the update
  // pass never reports an update, and the other four have no events in the module.
  RateCounter updateCounter_{1000}, predictionCounter_{1000}, baroUpdateCounter_{1000},
      finalizeCounter_{1000}, appendedCounter_{1000}, notAppendedCounter_{1000};
};

}  // namespace crazysim::fw
