#include "firmware/crtp/platform_service.h"

#include <gtest/gtest.h>

#include "firmware/stack.h"
#include "tests/firmware/crtp/crtp_test_util.h"

namespace crazysim::fw {
namespace {

using testing::exchange;
using testing::Pack;
using testing::payload;

void run_ms(Crazyflie& cf, int ms) {
  SensorInput in;
  for (int i = 0; i < ms; ++i) cf.tick(in);
  cf.outbox().clear();
}

TEST(PlatformService, ArmingAndRecoveryRepliesCarrySuccessAndState) {
  Crazyflie cf{PlatformConfig{}};
  run_ms(cf, 200);
  // Disarm: [1, success, armed].
  auto r = exchange(cf, Pack().u8(1).u8(0).to(CrtpPort::Platform, 0));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{1, 1, 0}));
  // Arming is refused outside PreFlChecksPassed; the supervisor re-arms on its own there.
  r = exchange(cf, Pack().u8(1).u8(1).to(CrtpPort::Platform, 0));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{1, 0, 0}));
  run_ms(cf, 80);
  r = exchange(cf, Pack().u8(1).u8(1).to(CrtpPort::Platform, 0));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{1, 1, 1}));
  // Without the argument: no request, the state reported.
  r = exchange(cf, Pack().u8(1).to(CrtpPort::Platform, 0));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{1, 0, 1}));
  // Recovery of a drone that has not crashed succeeds; it is not crashed.
  r = exchange(cf, Pack().u8(2).to(CrtpPort::Platform, 0));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{2, 1, 1}));
  // User notification: an empty reply; an unknown command is echoed.
  r = exchange(cf, Pack().u8(3).u8(1).to(CrtpPort::Platform, 0));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].size, 0);
  r = exchange(cf, Pack().u8(9).u8(4).to(CrtpPort::Platform, 0));
  EXPECT_EQ(payload(r[0]), (std::vector<std::uint8_t>{9, 4}));
}

TEST(AppChannel, QueuesTenPacketsFlagsOverflowAndSends) {
  Crazyflie cf{PlatformConfig{}};
  for (std::uint8_t i = 0; i < 11; ++i) {
    EXPECT_TRUE(exchange(cf, Pack().u8(i).u8(42).to(CrtpPort::Platform, 2)).empty());
  }
  AppChannel& app = cf.stack().app_channel;
  EXPECT_EQ(app.queued(), 10u);
  EXPECT_TRUE(app.has_overflow_occurred());
  EXPECT_FALSE(app.has_overflow_occurred());  // cleared by reading it
  std::uint8_t buf[30];
  EXPECT_EQ(app.receive(buf, sizeof buf), 2u);
  EXPECT_EQ(buf[0], 0);
  EXPECT_EQ(app.receive(buf, 1), 1u);  // truncated to the buffer
  EXPECT_EQ(buf[0], 1);
  std::uint8_t big[40] = {7};
  std::vector<CrtpPacket> out;
  app.send(big, sizeof big, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].port(), 13);
  EXPECT_EQ(out[0].channel(), 2);
  EXPECT_EQ(out[0].size, 30);  // APPCHANNEL_MTU
  EXPECT_EQ(out[0].data[0], 7);
}

}  // namespace
}  // namespace crazysim::fw
