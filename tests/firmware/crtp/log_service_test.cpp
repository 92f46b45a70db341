#include "firmware/crtp/log_service.h"

#include <gtest/gtest.h>

#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"
#include "tests/firmware/toy_quad.h"

namespace crazysim::fw {
namespace {

using testing::exchange;
using testing::f32_at;
using testing::Pack;
using testing::payload;
using testing::u16_at;
using testing::u32_at;

std::uint16_t log_id(Crazyflie& cf, const char* name) {
  return static_cast<std::uint16_t>(cf.stack().registry.find_log(name));
}

std::vector<CrtpPacket> run_ms(Crazyflie& cf, int ms) {
  std::vector<CrtpPacket> data;
  SensorInput in;
  for (int i = 0; i < ms; ++i) {
    cf.outbox().clear();
    cf.tick(in);
    for (const auto& p : cf.outbox()) {
      if (p.port() == 5 && p.channel() == 2) data.push_back(p);
    }
  }
  cf.outbox().clear();
  return data;
}

TEST(LogToc, InfoV2AndItem) {
  Crazyflie cf{PlatformConfig{}};
  auto r = exchange(cf, Pack().u8(3).to(CrtpPort::Log, 0));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size, 9);
  EXPECT_EQ(u16_at(r[0], 1), cf.stack().registry.logs().size());
  EXPECT_EQ(u32_at(r[0], 3), cf.stack().registry.log_toc_crc());
  EXPECT_EQ(r[0].data[7], 16);
  EXPECT_EQ(r[0].data[8], 128);
  const std::uint16_t id = log_id(cf, "pm.vbat");
  r = exchange(cf, Pack().u8(2).u16(id).to(CrtpPort::Log, 0));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{2, static_cast<std::uint8_t>(id),
                                                      static_cast<std::uint8_t>(id >> 8), 7, 'p',
                                                      'm', 0, 'v', 'b', 'a', 't', 0}));
  const std::uint16_t m1 = log_id(cf, "motor.m1");
  r = exchange(cf, Pack().u8(2).u16(m1).to(CrtpPort::Log, 0));
  EXPECT_EQ(r[0].data[3], 2);  // uint16, as motors.c
  // The v1 TOC commands are gone from the real firmware: silence.
  EXPECT_TRUE(exchange(cf, Pack().u8(1).to(CrtpPort::Log, 0)).empty());
  EXPECT_TRUE(exchange(cf, Pack().u8(0).u8(0).to(CrtpPort::Log, 0)).empty());
}

TEST(LogBlocks, CreateStartDataStopDelete) {
  Crazyflie cf{PlatformConfig{}};
  // cflib: CREATE_BLOCK_V2 [6, id, (fetch_as | stored_as << 4), u16 var]...
  auto r = exchange(cf, Pack()
                            .u8(6)
                            .u8(5)
                            .u8(7)
                            .u16(log_id(cf, "pm.vbat"))
                            .u8(2)
                            .u16(log_id(cf, "motor.m1"))
                            .to(CrtpPort::Log, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{6, 5, 0}));
  r = exchange(cf, Pack().u8(6).u8(5).u8(7).u16(0).to(CrtpPort::Log, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{6, 5, 17}));  // EEXIST
  // START (cflib): u8 period in 10 ms units.
  r = exchange(cf, Pack().u8(3).u8(5).u8(10).to(CrtpPort::Log, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{3, 5, 0}));
  auto data = run_ms(cf, 350);
  ASSERT_EQ(data.size(), 3u);  // at 100, 200, 300 ms
  EXPECT_EQ(data[0].data[0], 5);
  const std::uint32_t ts0 = data[0].data[1] | (data[0].data[2] << 8) | (data[0].data[3] << 16);
  const std::uint32_t ts1 = data[1].data[1] | (data[1].data[2] << 8) | (data[1].data[3] << 16);
  EXPECT_EQ(ts1 - ts0, 100u);
  ASSERT_EQ(data[0].size, 4 + 4 + 2);
  EXPECT_NEAR(f32_at(data[0], 4), 4.2f, 1e-3);
  EXPECT_EQ(u16_at(data[0], 8), 0);  // motors off on the ground
  r = exchange(cf, Pack().u8(4).u8(5).to(CrtpPort::Log, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{4, 5, 0}));
  EXPECT_TRUE(run_ms(cf, 300).empty());
  // START_V2 with a ms period.
  exchange(cf, Pack().u8(8).u8(5).u16(20).to(CrtpPort::Log, 1));
  EXPECT_EQ(run_ms(cf, 100).size(), 5u);
  r = exchange(cf, Pack().u8(2).u8(5).to(CrtpPort::Log, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{2, 5, 0}));
  EXPECT_TRUE(run_ms(cf, 100).empty());
  r = exchange(cf, Pack().u8(3).u8(5).u8(10).to(CrtpPort::Log, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{3, 5, 2}));  // ENOENT
}

TEST(LogBlocks, LimitsAndErrors) {
  Crazyflie cf{PlatformConfig{}};
  const std::uint16_t v = log_id(cf, "stateEstimate.x");
  Pack big;
  big.u8(6).u8(1);
  for (int i = 0; i < 7; ++i) big.u8(7).u16(v);  // 28 bytes > 26
  auto r = exchange(cf, big.to(CrtpPort::Log, 1));
  EXPECT_EQ(r[0].data[2], 7);  // E2BIG at the seventh float
  // As logAppendBlockV2: the block exists with the six floats added before the refusal.
  EXPECT_EQ(cf.stack().log_service.block_count(), 1);
  EXPECT_EQ(cf.stack().log_service.op_count(), 6);
  r = exchange(cf, Pack().u8(6).u8(1).u8(7).u16(v).to(CrtpPort::Log, 1));
  EXPECT_EQ(r[0].data[2], 17);  // EEXIST
  r = exchange(cf, Pack().u8(2).u8(1).to(CrtpPort::Log, 1));
  EXPECT_EQ(r[0].data[2], 0);
  EXPECT_EQ(cf.stack().log_service.op_count(), 0);
  r = exchange(cf, Pack().u8(6).u8(1).u8(7).u16(0xFFFF).to(CrtpPort::Log, 1));
  EXPECT_EQ(r[0].data[2], 2);  // ENOENT (a raw memory address: no such memory here)
  r = exchange(cf, Pack().u8(2).u8(1).to(CrtpPort::Log, 1));
  EXPECT_EQ(r[0].data[2], 0);  // the refused create left an empty block
  // Unknown control commands, the v1 create/append included, answer ENOEXEC.
  for (std::uint8_t cmd : {0, 1, 9, 200}) {
    r = exchange(cf, Pack().u8(cmd).u8(4).u8(7).u8(0).to(CrtpPort::Log, 1));
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{cmd, 4, 8})) << int(cmd);
  }
  for (int id = 0; id < 16; ++id) {
    r = exchange(cf,
                 Pack().u8(6).u8(static_cast<std::uint8_t>(id)).u8(7).u16(v).to(CrtpPort::Log, 1));
    ASSERT_EQ(r[0].data[2], 0);
  }
  r = exchange(cf, Pack().u8(6).u8(16).u8(7).u16(v).to(CrtpPort::Log, 1));
  EXPECT_EQ(r[0].data[2], 12);                                             // ENOMEM: 16 blocks
  r = exchange(cf, Pack().u8(7).u8(3).u8(7).u16(v).to(CrtpPort::Log, 1));  // append
  EXPECT_EQ(r[0].data[2], 0);
  EXPECT_EQ(cf.stack().log_service.op_count(), 17);
  r = exchange(cf, Pack().u8(5).to(CrtpPort::Log, 1));  // reset
  EXPECT_EQ(r[0].data[0], 5);
  EXPECT_EQ(cf.stack().log_service.block_count(), 0);
  EXPECT_EQ(cf.stack().log_service.op_count(), 0);
}

TEST(LogBlocks, CflibsStrayTypeByteIsIgnored) {
  // cflib fills a 30-byte CREATE_BLOCK_V2 with nine variables and the tenth's type byte,
  // then sends that variable again in an APPEND: the odom topic of Crazyswarm2 (12 FP16).
  Crazyflie cf{PlatformConfig{}};
  const char* names[12] = {"stateEstimate.x", "stateEstimate.y", "stateEstimate.z",
                           "stabilizer.yaw",  "stabilizer.roll", "stabilizer.pitch",
                           "kalman.statePX",  "kalman.statePY",  "kalman.statePZ",
                           "gyro.z",          "gyro.x",          "gyro.y"};
  Pack create;
  create.u8(6).u8(3);
  for (int i = 0; i < 9; ++i) create.u8(8).u16(log_id(cf, names[i]));
  create.u8(8);  // the stray byte
  const CrtpPacket c = create.to(CrtpPort::Log, 1);
  ASSERT_EQ(c.size, 30);
  auto r = exchange(cf, c);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{6, 3, 0}));
  Pack append;
  append.u8(7).u8(3);
  for (int i = 9; i < 12; ++i) append.u8(8).u16(log_id(cf, names[i]));
  r = exchange(cf, append.to(CrtpPort::Log, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{7, 3, 0}));
  EXPECT_EQ(cf.stack().log_service.op_count(), 12);
  exchange(cf, Pack().u8(3).u8(3).u8(10).to(CrtpPort::Log, 1));
  auto data = run_ms(cf, 150);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(data[0].size, 4 + 24);
}

// stateEstimateZ is compressed only while a block exists or when read by name: either way
// it is this tick's state.
TEST(LogBlocks, CompressedStateReadByBlockOrByName) {
  Crazyflie cf{testing::perfect_positioning()};
  TruePose pose;
  pose.pos_m[2] = 0.75f;
  for (int i = 0; i < 50; ++i) {
    cf.set_true_pose(pose);
    run_ms(cf, 1);
  }
  const float z = cf.stack().state.position.z;
  ASSERT_GT(z, 0.3f);
  EXPECT_EQ(*cf.log_value("stateEstimateZ.z"), static_cast<std::int16_t>(z * 1000.0f));
  // '<BBBHBH': create block 2 with stateEstimateZ.z (int16) and stateEstimate.z (float).
  exchange(cf, Pack()
                   .u8(6)
                   .u8(2)
                   .u8(5)
                   .u16(log_id(cf, "stateEstimateZ.z"))
                   .u8(7)
                   .u16(log_id(cf, "stateEstimate.z"))
                   .to(CrtpPort::Log, 1));
  exchange(cf, Pack().u8(3).u8(2).u8(1).to(CrtpPort::Log, 1));  // every 10 ms
  cf.set_true_pose(pose);
  auto data = run_ms(cf, 20);
  ASSERT_GE(data.size(), 1u);
  const float zb = f32_at(data.back(), 6);
  EXPECT_EQ(static_cast<std::int16_t>(u16_at(data.back(), 4)),
            static_cast<std::int16_t>(zb * 1000.0f));
}

TEST(LogBlocks, WireTypeConversionAndOneShot) {
  Crazyflie cf{PlatformConfig{}};
  run_ms(cf, 20);  // the nRF's first battery report (10 ms) replaces the boot value 3.7
  // pm.vbat (float) fetched as uint8 and fp16; one shot with period 0.
  exchange(cf, Pack()
                   .u8(6)
                   .u8(9)
                   .u8(1)
                   .u16(log_id(cf, "pm.vbat"))
                   .u8(8)
                   .u16(log_id(cf, "pm.vbat"))
                   .to(CrtpPort::Log, 1));
  exchange(cf, Pack().u8(3).u8(9).u8(0).to(CrtpPort::Log, 1));
  auto data = run_ms(cf, 50);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(data[0].data[4], 4);          // 4.2 truncated
  EXPECT_EQ(u16_at(data[0], 5), 0x4433);  // 4.2 in fp16 (4.19921875)
  // Integer wire types take the low bytes of the value as an int (no saturation):
  // pm.vbatMV 4200 fetched as uint8 is 4200 & 0xFF.
  exchange(cf, Pack().u8(6).u8(10).u8(1).u16(log_id(cf, "pm.vbatMV")).to(CrtpPort::Log, 1));
  exchange(cf, Pack().u8(3).u8(10).u8(0).to(CrtpPort::Log, 1));
  data = run_ms(cf, 5);
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(data[0].data[4], 4200 & 0xFF);
  EXPECT_EQ(float_to_half(1.0f), 0x3C00);
  EXPECT_EQ(float_to_half(-2.0f), 0xC000);
  EXPECT_EQ(float_to_half(1e6f), 0x7C00);
}

// A rate log takes its rate when a block reads it (log.c's by-function variables).
TEST(LogBlocks, RateLogsTakeTheirRateWhenABlockReadsThem) {
  Crazyflie cf{PlatformConfig{}};
  auto r = exchange(
      cf, Pack().u8(6).u8(3).u8(7).u16(log_id(cf, "stabilizer.rtStab")).to(CrtpPort::Log, 1));
  ASSERT_EQ(payload(r[0]), (std::vector<std::uint8_t>{6, 3, 0}));
  r = exchange(cf, Pack().u8(8).u8(3).u16(100).to(CrtpPort::Log, 1));  // every 100 ms
  const auto data = run_ms(cf, 1550);
  ASSERT_EQ(data.size(), 15u);  // at 100 .. 1500 ms
  // Over 500 ms, taken at the first read past it: 0 until 600 ms, then the loop runs since
  // the last rate (the first window from boot holds the tick at 0 ms too: 601 in 600 ms).
  EXPECT_EQ(f32_at(data[4], 4), 0.0f);  // 500 ms: the window is not over
  for (std::size_t k = 5; k < 11; ++k) EXPECT_FLOAT_EQ(f32_at(data[k], 4), 601.0f / 0.6f) << k;
  for (std::size_t k = 11; k < data.size(); ++k) EXPECT_FLOAT_EQ(f32_at(data[k], 4), 1000.0f) << k;
}

}  // namespace
}  // namespace crazysim::fw
