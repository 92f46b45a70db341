#include "firmware/estimator/sensfusion6.h"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/estimator/estimator_complementary.h"
#include "firmware/estimator/position_estimator_altitude.h"

namespace crazysim::fw {
namespace {

TEST(Sensfusion6, GainsAreTheRealDoubledValues) {
  Sensfusion6 s;
  EXPECT_FLOAT_EQ(s.twoKp, 0.8f);
  EXPECT_FLOAT_EQ(s.twoKi, 0.002f);
}

TEST(Sensfusion6, ConvergesToTheGravityDirectionWithRealSigns) {
  Sensfusion6 s;
  s.init();
  // Rolled right by 10 deg (right side down): gravity seen in the body has +y.
  const float a = 10.0f * 3.14159265f / 180.0f;
  for (int i = 0; i < 250 * 20; ++i) s.update_q(0, 0, 0, 0, std::sin(a), std::cos(a), 0.004f);
  float roll, pitch, yaw;
  s.euler_rpy(&roll, &pitch, &yaw);
  EXPECT_NEAR(roll, 10.0f, 0.5f);
  EXPECT_NEAR(pitch, 0.0f, 0.5f);
  // Nose down 10 deg: the accelerometer sees -x; the legacy pitch is negative.
  s.init();
  for (int i = 0; i < 250 * 20; ++i) s.update_q(0, 0, 0, -std::sin(a), 0, std::cos(a), 0.004f);
  s.euler_rpy(&roll, &pitch, &yaw);
  EXPECT_NEAR(pitch, -10.0f, 0.5f);
}

TEST(Sensfusion6, GyroIntegratesYaw) {
  Sensfusion6 s;
  s.init();
  for (int i = 0; i < 250; ++i) s.update_q(0, 0, 90.0f, 0, 0, 1, 0.004f);  // 90 deg/s, 1 s
  float roll, pitch, yaw;
  s.euler_rpy(&roll, &pitch, &yaw);
  EXPECT_NEAR(yaw, 90.0f, 0.5f);
  // A zero accelerometer sample skips the correction instead of producing NaN.
  s.update_q(0, 0, 0, 0, 0, 0, 0.004f);
  s.euler_rpy(&roll, &pitch, &yaw);
  EXPECT_TRUE(std::isfinite(roll));
}

TEST(AltitudeEstimator, BarometerUntilTofThenSurfaceFollowingLatches) {
  PositionEstimatorAltitude alt;
  state_t st;
  alt.estimate(&st, 2.0f, 0, UINT32_MAX, 0.01f);
  EXPECT_FLOAT_EQ(st.position.z, 2.0f);  // first baro sample initialises
  alt.estimate(&st, 3.0f, 0, UINT32_MAX, 0.01f);
  EXPECT_NEAR(st.position.z, 0.9f * 2.0f + 0.1f * 3.0f, 1e-6);
  EXPECT_EQ(st.position.x, 0.0f);
  const float before = st.position.z;
  alt.estimate(&st, 3.0f, 0.5f, 10, 0.01f);  // fresh ToF
  EXPECT_NEAR(st.position.z, 0.9f * before + 0.1f * 0.5f, 1e-6);
  const float held = st.position.z;
  alt.estimate(&st, 100.0f, 0.5f, 80, 0.01f);  // stale ToF: z held, baro ignored
  EXPECT_FLOAT_EQ(st.position.z, held);
}

TEST(AltitudeEstimator, VelocityFromDeadbandedAcceleration) {
  PositionEstimatorAltitude alt;
  alt.update_velocity(0.03f, 0.004f);  // inside the 0.04 g deadband
  EXPECT_FLOAT_EQ(alt.velocityZ, 0.0f);
  alt.update_velocity(0.14f, 0.004f);
  EXPECT_NEAR(alt.velocityZ, 0.1f * 0.004f * 9.81f * 0.995f, 1e-7);
}

TEST(EstimatorComplementaryTask, IgnoresPositionMeasurements) {
  EstimatorComplementary est;
  est.init();
  MeasurementQueue q;
  Measurement m;
  m.type = MeasurementType::Position;
  m.pos[0] = 5;
  q.push(m);
  state_t st;
  sensorData_t s;
  s.acc.z = 1;
  for (std::uint32_t t = 1; t <= 100; ++t) est.update(&st, s, q, false, t);
  EXPECT_EQ(q.size(), 0);
  EXPECT_EQ(st.position.x, 0.0f);
}

}  // namespace
}  // namespace crazysim::fw
