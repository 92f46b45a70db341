#include "firmware/crtp/mem_service.h"

#include <gtest/gtest.h>

#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::exchange;
using testing::Pack;
using testing::payload;

TEST(MemService, CountInfoReadWrite) {
  Crazyflie cf{PlatformConfig{}};
  auto r = exchange(cf, Pack().u8(1).to(CrtpPort::Mem, 0));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{1, 1}));
  r = exchange(cf, Pack().u8(2).u8(0).to(CrtpPort::Mem, 0));
  EXPECT_EQ(payload(r[0]),
            (std::vector<std::uint8_t>{2, 0, 0x12, 0x00, 0x10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  r = exchange(cf, Pack().u8(2).u8(4).to(CrtpPort::Mem, 0));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{2, 4}));  // no such memory

  Pack w;
  w.u8(0).u32(100);
  for (int i = 0; i < 25; ++i) w.u8(static_cast<std::uint8_t>(i + 1));
  r = exchange(cf, w.to(CrtpPort::Mem, 2));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0, 100, 0, 0, 0, 0}));
  r = exchange(cf, Pack().u8(0).u32(110).u8(5).to(CrtpPort::Mem, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0, 110, 0, 0, 0, 0, 11, 12, 13, 14, 15}));
  r = exchange(cf, Pack().u8(0).u32(4090).u8(10).to(CrtpPort::Mem, 1));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0, 0xFA, 0x0F, 0, 0, 5}));  // EIO
  r = exchange(cf, Pack().u8(0).u32(4095).u8(1).u8(2).to(CrtpPort::Mem, 2));
  EXPECT_EQ(r[0].data[5], 5);
  EXPECT_EQ(cf.stack().hlc.memory.bytes[4095], 0);
}

}  // namespace
}  // namespace crazysim::fw
