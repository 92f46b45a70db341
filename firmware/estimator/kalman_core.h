// The error-state extended Kalman filter of the Crazyflie (kalman_core.c, after Mueller
// et al. 2015): 9 states (world position, body-frame velocity, attitude error) with the
// attitude kept apart as a quaternion. Fixed-size arrays: nothing allocates.
#pragma once

#include <cstdint>

#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

enum KalmanState : int { kcX = 0, kcY, kcZ, kcPX, kcPY, kcPZ, kcD0, kcD1, kcD2, kcDim };

// Tunable noise and initial values (the kalman.* params).
struct KalmanCoreParams {
  float stdDevInitialPosition_xy = 100.0f;
  float stdDevInitialPosition_z = 1.0f;
  float stdDevInitialVelocity = 0.01f;
  float stdDevInitialAttitude_rollpitch = 0.01f;
  float stdDevInitialAttitude_yaw = 0.01f;
  float procNoiseAcc_xy = 0.5f;
  float procNoiseAcc_z = 1.0f;
  float procNoiseVel = 0.0f;
  float procNoisePos = 0.0f;
  float procNoiseAtt = 0.0f;
  float measNoiseBaro = 2.0f;                               // meters
  float measNoiseGyro_rollpitch = 0.1f;                     // rad/s
  float measNoiseGyro_yaw = 0.1f;                           // rad/s
  float initialX = 0.0f, initialY = 0.0f, initialZ = 0.0f;  // m
  float initialYaw = 0.0f;                                  // rad
};

struct KalmanCore {
  float S[kcDim];  // state
  float q[4];      // attitude quaternion w, x, y, z
  float R[3][3];   // body to world
  float P[kcDim][kcDim];
  float initialQuaternion[4];
  std::uint32_t lastPredictionMs = 0;
  std::uint32_t lastProcessNoiseUpdateMs = 0;
  bool isUpdated = false;
  // The last flow update's predicted and measured flow (mm_flow.c, kalman_pred.*): pixels
  // over the sample's dt, in the deck's x and y; kept across resets, as the real statics.
  float predictedNX = 0, predictedNY = 0, measuredNX = 0, measuredNY = 0;

  void init(const KalmanCoreParams& params, std::uint32_t now_ms);
  // acc in m/s^2 and gyro in rad/s, averaged over the interval since the last prediction.
  void predict(const Axis3f& acc, const Axis3f& gyro, std::uint32_t now_ms, bool quad_is_flying);
  void add_process_noise(const KalmanCoreParams& params, std::uint32_t now_ms);
  // h: measurement row, error: measured - predicted, std: measurement noise.
  void scalar_update(const float h[kcDim], float error, float std_meas_noise);
  void update_with_position(const float pos[3], float std_dev);
  void update_with_pose(const float pos[3], const float quat_xyzw[4], float std_dev_pos,
                        float std_dev_quat);
  void update_with_tof(float distance_m, float std_dev);
  // dpixel in the flow deck's units (0.1 pixel), dt s, gyro deg/s.
  void update_with_flow(float dpixel_x, float dpixel_y, float dt, float std_dev,
                        const Axis3f& gyro_dps);
  void update_with_height(float height_m, float std_dev);
  // Moves the attitude error into the quaternion and rotates the covariance (only when a
  // prediction or measurement came since the last: isUpdated).
  void finalize();
  void externalize(state_t* state, const Axis3f& acc_g, std::uint32_t now_ms) const;
  // kalmanSupervisorIsStateWithinBounds: |position| <= max_pos (m) and |velocity| <= max_vel
  // (m/s) on every axis; a bound <= 0 is not checked (kalman.maxPos, kalman.maxVel).
  bool state_within_bounds(float max_pos, float max_vel) const;

  // The firmware's symmetrise-and-bound pass over P (after every change of P).
  void enforce_bounds();
  // The same pass after a change of the diagonal only (the process noise, every tick): on
  // a matrix the last full pass left symmetric, capped and with no entry whose half is
  // inexact, only the diagonal can change, so only it is visited (bit for bit the full
  // pass's result). P written from outside between the two must be followed by
  // enforce_bounds().
  void enforce_bounds_after_diagonal_change();

 private:
  void update_rotation();
  bool bounds_clean_ = false;  // set by enforce_bounds(), cleared by init()
};

}  // namespace crazysim::fw
