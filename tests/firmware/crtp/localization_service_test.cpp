#include "firmware/crtp/localization_service.h"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/quatcompress.h"
#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::Pack;

TEST(QuatCompress, RoundTripAndLayout) {
  const float q[4] = {0.1f, -0.2f, 0.3f, std::sqrt(1.0f - 0.14f)};
  const std::uint32_t c = quat_compress(q);
  EXPECT_EQ(c >> 30, 3u);  // w is the largest
  // x = 0.1: sign 0, magnitude round(0.1 * 511 / sqrt(1/2)) = 72 in bits 29..20.
  EXPECT_EQ((c >> 20) & 0x3FF, 72u);
  EXPECT_EQ((c >> 10) & 0x3FF, (1u << 9) | 145u);  // y = -0.2: sign bit set
  float d[4];
  quat_decompress(c, d);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(d[i], q[i], 2e-3) << i;
  // A negative largest component flips all signs (same rotation).
  const float n[4] = {-q[0], -q[1], -q[2], -q[3]};
  quat_decompress(quat_compress(n), d);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(d[i], q[i], 2e-3) << i;
}

TEST(Localization, ExtPositionAndPoseQueueMeasurements) {
  PlatformConfig config;
  config.radio_id = 0xE7;
  Crazyflie cf{config};
  Stack& s = cf.stack();
  cf.receive(Pack().f(1.0f).f(2.0f).f(0.5f).to(CrtpPort::Localization, 0));
  ASSERT_EQ(s.measurements.size(), 1);
  Measurement m;
  ASSERT_TRUE(s.measurements.pop(&m));
  EXPECT_EQ(m.type, MeasurementType::Position);
  EXPECT_FLOAT_EQ(m.pos[1], 2.0f);
  EXPECT_FLOAT_EQ(m.std_dev, 0.01f);

  cf.receive(Pack()
                 .u8(8)
                 .f(1)
                 .f(2)
                 .f(3)
                 .f(0)
                 .f(0)
                 .f(0.7071068f)
                 .f(0.7071068f)
                 .to(CrtpPort::Localization, 1));
  ASSERT_TRUE(s.measurements.pop(&m));
  EXPECT_EQ(m.type, MeasurementType::Pose);
  EXPECT_FLOAT_EQ(m.quat[2], 0.7071068f);
  EXPECT_FLOAT_EQ(m.std_dev_quat, 4.5e-3f);
  EXPECT_FLOAT_EQ(*cf.log_value("locSrv.z"), 3.0f);

  // Packed positions: only the entry with this drone's id.
  cf.receive(Pack().u8(1).i16(100).i16(200).i16(300).u8(0xE7).i16(-1500).i16(250).i16(1000).to(
      CrtpPort::Localization, 2));
  ASSERT_EQ(s.measurements.size(), 1);
  ASSERT_TRUE(s.measurements.pop(&m));
  EXPECT_FLOAT_EQ(m.pos[0], -1.5f);
  EXPECT_FLOAT_EQ(m.pos[2], 1.0f);

  const float q[4] = {0, 0, 0.3826834f, 0.9238795f};
  cf.receive(Pack()
                 .u8(9)
                 .u8(0xE7)
                 .i16(10)
                 .i16(20)
                 .i16(30)
                 .u32(quat_compress(q))
                 .to(CrtpPort::Localization, 1));
  ASSERT_TRUE(s.measurements.pop(&m));
  EXPECT_EQ(m.type, MeasurementType::Pose);
  EXPECT_NEAR(m.quat[2], 0.3826834f, 2e-3);
  EXPECT_FLOAT_EQ(m.pos[2], 0.03f);

  // Short packets and NaN are dropped.
  cf.receive(Pack().f(1.0f).to(CrtpPort::Localization, 0));
  cf.receive(Pack().f(NAN).f(0).f(0).to(CrtpPort::Localization, 0));
  EXPECT_EQ(s.measurements.size(), 0);
}

TEST(Localization, TickOfTheLastOwnPosition) {
  PlatformConfig config;
  config.radio_id = 0xE7;
  Crazyflie cf{config};
  SensorInput in;
  EXPECT_EQ(*cf.log_value("locSrvZ.tick"), 0.0);
  while (cf.tick_count() < 1234) cf.tick(in);
  cf.receive(Pack().f(1.0f).f(2.0f).f(0.5f).to(CrtpPort::Localization, 0));
  EXPECT_EQ(*cf.log_value("locSrvZ.tick"), 1234.0);  // the drone's clock, ms
  // Another drone's packed position does not count; this drone's does.
  while (cf.tick_count() < 2000) cf.tick(in);
  cf.receive(Pack().u8(1).i16(100).i16(200).i16(300).to(CrtpPort::Localization, 2));
  EXPECT_EQ(*cf.log_value("locSrvZ.tick"), 1234.0);
  cf.receive(Pack().u8(0xE7).i16(100).i16(200).i16(300).to(CrtpPort::Localization, 2));
  EXPECT_EQ(*cf.log_value("locSrvZ.tick"), 2000.0);
  // A pose too, and the real log is 16 bits wide: 70000 ms reads 70000 - 65536.
  while (cf.tick_count() < 70000) cf.tick(in);
  cf.receive(Pack().u8(8).f(1).f(2).f(3).f(0).f(0).f(0).f(1).to(CrtpPort::Localization, 1));
  EXPECT_EQ(*cf.log_value("locSrvZ.tick"), 70000.0 - 65536.0);
}

TEST(Localization, EmergencyStopLocks) {
  Crazyflie cf{PlatformConfig{}};
  SensorInput in;
  for (int i = 0; i < 200; ++i) cf.tick(in);
  EXPECT_TRUE(cf.stack().supervisor.can_fly());
  cf.receive(Pack().u8(3).to(CrtpPort::Localization, 1));
  for (int i = 0; i < 80; ++i) cf.tick(in);  // two 25 Hz runs: free fall, then Locked
  EXPECT_TRUE(cf.stack().supervisor.is_locked());
  EXPECT_FALSE(cf.stack().supervisor.can_fly());
}

}  // namespace
}  // namespace crazysim::fw
