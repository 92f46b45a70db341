#include "firmware/crtp/log_service.h"

#include <gtest/gtest.h>

#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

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
  EXPECT_EQ(r[0].data[3], 3);  // uint32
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
  EXPECT_EQ(r[0].data[2], 7);  // E2BIG
  r = exchange(cf, Pack().u8(6).u8(1).u8(7).u16(0xFFFF).to(CrtpPort::Log, 1));
  EXPECT_EQ(r[0].data[2], 2);  // ENOENT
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

TEST(LogBlocks, WireTypeConversionAndOneShot) {
  Crazyflie cf{PlatformConfig{}};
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
  EXPECT_EQ(float_to_half(1.0f), 0x3C00);
  EXPECT_EQ(float_to_half(-2.0f), 0xC000);
  EXPECT_EQ(float_to_half(1e6f), 0x7C00);
}

}  // namespace
}  // namespace crazysim::fw
