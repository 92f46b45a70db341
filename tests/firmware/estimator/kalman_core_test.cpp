#include "firmware/estimator/kalman_core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "firmware/estimator/estimator_kalman.h"

namespace crazysim::fw {
namespace {

TEST(KalmanCore, InitialCovarianceFromTheSpec) {
  KalmanCore k;
  k.init(KalmanCoreParams{}, 0);
  EXPECT_FLOAT_EQ(k.P[kcX][kcX], 10000.0f);  // std 100 m, squared
  EXPECT_FLOAT_EQ(k.P[kcZ][kcZ], 1.0f);
  EXPECT_FLOAT_EQ(k.P[kcPX][kcPX], 1e-4f);
  EXPECT_FLOAT_EQ(k.P[kcD2][kcD2], 1e-4f);
  k.add_process_noise(KalmanCoreParams{}, 1);
  EXPECT_FLOAT_EQ(k.P[kcX][kcX], 100.0f);  // bounded to 100 at the first enforcement
}

// The per-tick pass after the process noise visits only the diagonal when the last full
// pass left nothing else to change: bit for bit the full pass, subnormals included.
TEST(KalmanCore, DiagonalOnlyBoundsPassEqualsTheFullOne) {
  const float odd_subnormal = std::ldexp(3.0f, -149);   // 0.5 x + 0.5 x != x
  const float even_subnormal = std::ldexp(4.0f, -149);  // exact
  const float specials[] = {0.3f,           -1e-20f, even_subnormal, odd_subnormal,
                            -odd_subnormal, 1e-38f,  250.0f,         0.0f};
  for (int round = 0; round < 8; ++round) {
    KalmanCore a;
    a.init(KalmanCoreParams{}, 0);
    for (int i = 0; i < kcDim; ++i)
      for (int j = 0; j < kcDim; ++j)
        if (i != j) a.P[i][j] = specials[(i * 7 + j * 3 + round) % 8] * (i < j ? 1.0f : 0.5f);
    a.enforce_bounds();
    KalmanCore b = a;
    const float diag[] = {1e-9f, 5.0f, 150.0f, INFINITY, NAN, 1e-3f, 0.25f, -1.0f, 1.0f};
    for (int i = 0; i < kcDim; ++i) {
      a.P[i][i] += diag[(i + round) % 9];
      b.P[i][i] += diag[(i + round) % 9];
    }
    a.enforce_bounds_after_diagonal_change();
    b.enforce_bounds();
    for (int i = 0; i < kcDim; ++i)
      for (int j = 0; j < kcDim; ++j)
        EXPECT_EQ(std::memcmp(&a.P[i][j], &b.P[i][j], 4), 0) << round << " " << i << " " << j;
  }
}

TEST(KalmanCore, RestingPredictionStaysPut) {
  KalmanCore k;
  KalmanCoreParams p;
  k.init(p, 0);
  const Axis3f acc{0, 0, 9.81f}, gyro{0, 0, 0};
  for (std::uint32_t t = 10; t <= 2000; t += 10) {
    k.predict(acc, gyro, t, false);
    k.add_process_noise(p, t);
    k.finalize();
  }
  EXPECT_NEAR(k.S[kcZ], 0.0f, 1e-3);
  EXPECT_NEAR(k.S[kcPZ], 0.0f, 1e-3);
}

TEST(KalmanCore, PositionUpdatesConvergeAndShrinkVariance) {
  KalmanCore k;
  KalmanCoreParams p;
  k.init(p, 0);
  const float pos[3] = {1.0f, -2.0f, 0.5f};
  for (std::uint32_t t = 10; t <= 1000; t += 10) {
    k.predict({0, 0, 9.81f}, {0, 0, 0}, t, false);
    k.add_process_noise(p, t);
    k.update_with_position(pos, 0.01f);
    k.finalize();
  }
  EXPECT_NEAR(k.S[kcX], 1.0f, 0.01f);
  EXPECT_NEAR(k.S[kcY], -2.0f, 0.01f);
  EXPECT_NEAR(k.S[kcZ], 0.5f, 0.01f);
  EXPECT_LT(k.P[kcX][kcX], 1e-3f);
}

TEST(KalmanCore, PoseUpdateCorrectsYaw) {
  KalmanCore k;
  KalmanCoreParams p;
  k.init(p, 0);
  const float pos[3] = {0, 0, 0};
  const float yaw = 0.5f;
  const float q[4] = {0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
  for (std::uint32_t t = 10; t <= 2000; t += 10) {
    k.predict({0, 0, 9.81f}, {0, 0, 0}, t, true);
    k.add_process_noise(p, t);
    k.update_with_pose(pos, q, 0.01f, 4.5e-3f);
    k.finalize();
  }
  state_t st;
  k.externalize(&st, {0, 0, 1}, 2000);
  EXPECT_NEAR(st.attitude.yaw, 0.5f * 180.0f / 3.14159265f, 0.5f);
}

TEST(KalmanCore, TofUpdatesHeightAndIgnoresSteepTilt) {
  KalmanCore k;
  KalmanCoreParams p;
  k.init(p, 0);
  for (std::uint32_t t = 10; t <= 1000; t += 10) {
    k.predict({0, 0, 9.81f}, {0, 0, 0}, t, true);
    k.add_process_noise(p, t);
    k.update_with_tof(0.8f, 0.0025f);
    k.finalize();
  }
  EXPECT_NEAR(k.S[kcZ], 0.8f, 0.01f);
  const float z = k.S[kcZ];
  k.R[2][2] = 0.05f;  // nearly on its side: no update
  k.update_with_tof(3.0f, 0.0025f);
  EXPECT_FLOAT_EQ(k.S[kcZ], z);
}

TEST(KalmanCore, FlowMeasuresBodyVelocity) {
  KalmanCore k;
  KalmanCoreParams p;
  k.init(p, 0);
  k.S[kcZ] = 1.0f;
  // Moving at 0.3 m/s forward at 1 m: the deck counts k * vx / z (10 per pixel).
  const float dt = 0.01f, kk = 35.0f * dt / 0.71674f;
  for (std::uint32_t t = 10; t <= 3000; t += 10) {
    // Not flying: the accelerometer's full vector keeps the tilt observable.
    k.predict({0, 0, 9.81f}, {0, 0, 0}, t, false);
    k.add_process_noise(p, t);
    k.update_with_flow(10.0f * kk * 0.3f, 0.0f, dt, 2.0f, {0, 0, 0});
    k.update_with_tof(1.0f, 0.0025f);
    k.finalize();
  }
  EXPECT_NEAR(k.S[kcZ], 1.0f, 0.01f) << k.S[kcPZ];
  // Not exact: with no accelerometer evidence, the flow also tilts the estimate a little
  // and gravity then biases the velocity (the real filter does the same on these inputs).
  EXPECT_NEAR(k.S[kcPX], 0.3f, 0.05f);
  EXPECT_NEAR(k.S[kcPY], 0.0f, 0.02f);
}

// kalman_pred.*: the flow the filter expects and the flow the deck measured, in pixels over
// the sample: k * (vx R22 / z - wy) for x, k * (vy R22 / z + wx) for y, k = Npix dt / aperture.
TEST(KalmanCore, FlowPredictionAndMeasurementLogged) {
  KalmanCore k;
  KalmanCoreParams p;
  k.init(p, 0);
  k.S[kcZ] = 0.5f;
  k.S[kcPX] = 0.3f;   // forward
  k.S[kcPY] = -0.2f;  // to the right
  const float dt = 0.01f, kk = 35.0f * dt / 0.71674f;
  k.update_with_flow(12.0f, -7.0f, dt, 2.0f, {0, 0, 0});
  EXPECT_NEAR(k.predictedNX, kk * 0.3f / 0.5f, 1e-5f);  // 0.293 px: forward is +x flow
  EXPECT_NEAR(k.predictedNY, -kk * 0.2f / 0.5f, 1e-5f);
  EXPECT_FLOAT_EQ(k.measuredNX, 1.2f);  // the deck counts tenths of a pixel
  EXPECT_FLOAT_EQ(k.measuredNY, -0.7f);
  // Hovering still while pitching at 10 deg/s: the rotation alone moves the image.
  k.init(p, 0);
  k.S[kcZ] = 1.0f;
  k.update_with_flow(0.0f, 0.0f, dt, 2.0f, {0, 10.0f, 0});
  EXPECT_NEAR(k.predictedNX, -kk * 10.0f * 3.14159265f / 180.0f, 1e-5f);
  EXPECT_NEAR(k.predictedNY, 0.0f, 1e-6f);
  k.update_with_flow(0.0f, 0.0f, dt, 2.0f, {-10.0f, 0, 0});
  EXPECT_NEAR(k.predictedNY, -kk * 10.0f * 3.14159265f / 180.0f, 1e-5f);
  // Below 10 cm the height is taken as 10 cm.
  k.init(p, 0);
  k.S[kcPX] = 0.1f;
  k.update_with_flow(0.0f, 0.0f, dt, 2.0f, {0, 0, 0});
  EXPECT_NEAR(k.predictedNX, kk * 0.1f / 0.1f, 1e-5f);
}

TEST(EstimatorKalmanTask, ResetsWhenOutOfBounds) {
  EstimatorKalman est;
  est.init();
  MeasurementQueue q;
  state_t st;
  sensorData_t s;
  s.acc.z = 1;
  for (std::uint32_t t = 1; t <= 50; ++t) est.update(&st, s, q, false, t);
  est.core.S[kcX] = 500.0f;  // far outside the 100 m bound
  for (std::uint32_t t = 51; t <= 80; ++t) est.update(&st, s, q, false, t);
  EXPECT_NEAR(st.position.x, 0.0f, 1e-3);
}

}  // namespace
}  // namespace crazysim::fw
