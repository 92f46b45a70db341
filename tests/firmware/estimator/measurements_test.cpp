// The estimator's measurement queue (estimator.c): what it takes and refuses, and the rates
// of both (estimator.rtApnd, estimator.rtRej).
#include "firmware/estimator/measurements.h"

#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::Pack;

TEST(MeasurementQueue, HoldsTwentyAndCountsWhatItRefuses) {
  MeasurementQueue q;
  Measurement m;
  for (int i = 0; i < MeasurementQueue::kCapacity; ++i) EXPECT_TRUE(q.push(m));
  EXPECT_FALSE(q.push(m));
  EXPECT_EQ(q.appended.count(), 20u);
  EXPECT_EQ(q.rejected.count(), 1u);
}

// A fresh barometer reading counts too, as the sensors task enqueues it.
TEST(MeasurementQueue, TheSensorsSamplesCountAsAppended) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  in.acc_g[2] = 1.0f;
  for (int i = 0; i < 2000; ++i) {
    in.baro_fresh = cf.tick_count() % 20 == 0;  // 50 Hz
    cf.tick(in);
  }
  EXPECT_NEAR(*cf.log_value("estimator.rtApnd"), 2050.0, 3.0);
}

TEST(MeasurementQueue, RatesOfAppendedAndRejected) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  Crazyflie cf{config};
  SensorInput in;
  in.acc_g[2] = 1.0f;
  const CrtpPacket position = Pack().f(0.0f).f(0.0f).f(0.0f).to(CrtpPort::Localization, 0);
  // 50 positions a second, one every 20 ms: all taken (Kalman empties the queue each tick),
  // besides the sensors task's gyro and acceleration samples, 1000 each a second.
  for (int i = 0; i < 2000; ++i) {
    if (cf.tick_count() % 20 == 0) cf.receive(position);
    cf.tick(in);
  }
  EXPECT_NEAR(*cf.log_value("estimator.rtApnd"), 2050.0, 3.0);
  EXPECT_EQ(*cf.log_value("estimator.rtRej"), 0.0);
  // Bursts of 25 in one millisecond, ten a second: 20 fit, 5 are refused each time.
  for (int i = 0; i < 2000; ++i) {
    if (cf.tick_count() % 100 == 0)
      for (int k = 0; k < 25; ++k) cf.receive(position);
    cf.tick(in);
  }
  EXPECT_NEAR(*cf.log_value("estimator.rtApnd"), 2200.0, 23.0);
  EXPECT_NEAR(*cf.log_value("estimator.rtRej"), 50.0, 6.0);
}

}  // namespace
}  // namespace crazysim::fw
