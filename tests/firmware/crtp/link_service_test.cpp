#include <gtest/gtest.h>

#include <string>

#include "firmware/crtp/console.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::exchange;
using testing::Pack;
using testing::payload;

TEST(LinkService, EchoSourceSinkNull) {
  Crazyflie cf{PlatformConfig{}};
  const CrtpPacket echo = Pack().u8(1).u8(2).u8(3).to(CrtpPort::Link, 0);
  auto r = exchange(cf, echo);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), payload(echo));
  EXPECT_EQ(r[0].header, echo.header);

  r = exchange(cf, Pack().u8(0).to(CrtpPort::Link, 1));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size, 30);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(r[0].data.data()), 18), "Bitcraze Crazyflie");
  for (int i = 18; i < 30; ++i) EXPECT_EQ(r[0].data[i], 0);
  EXPECT_EQ(r[0].port(), 15);
  EXPECT_EQ(r[0].channel(), 1);

  EXPECT_TRUE(exchange(cf, Pack().u8(9).to(CrtpPort::Link, 2)).empty());
  CrtpPacket null_packet;
  null_packet.header = 0xFF;  // the radio poll
  EXPECT_TRUE(exchange(cf, null_packet).empty());
}

TEST(PlatformService, ProtocolVersionFirmwareAndName) {
  PlatformConfig config;
  config.name = "cf7";
  Crazyflie cf{config};
  auto r = exchange(cf, Pack().u8(0).to(CrtpPort::Platform, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{0, 12, 0, 0, 0}));
  r = exchange(cf, Pack().u8(2).to(CrtpPort::Platform, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].data[0], 2);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(r[0].data.data() + 1), r[0].size - 1), "cf7");
  r = exchange(cf, Pack().u8(1).to(CrtpPort::Platform, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_GT(r[0].size, 1);
  EXPECT_TRUE(exchange(cf, Pack().u8(77).to(CrtpPort::Platform, 1)).empty());
}

TEST(Console, SplitsTextInto30BytePackets) {
  std::vector<CrtpPacket> out;
  Console::print("0123456789012345678901234567890123456789", out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].size, 30);
  EXPECT_EQ(out[1].size, 10);
  EXPECT_EQ(out[0].port(), 0);
}

}  // namespace
}  // namespace crazysim::fw
