#include "runtime/ground/mpc/rpyt.h"

#include <gtest/gtest.h>

#include <cstring>

namespace crazysim::rt::mpc {
namespace {

float f32(const fw::CrtpPacket& p, int at) {
  float v;
  std::memcpy(&v, p.data.data() + at, 4);
  return v;
}

TEST(Rpyt, PacketLayoutIsCflibs) {
  const fw::CrtpPacket p = cflib_setpoint(5.0f, 3.0f, -20.0f, 40000);
  EXPECT_EQ(p.port(), 3);
  EXPECT_EQ(p.channel(), 0);
  ASSERT_EQ(p.size, 14);
  EXPECT_EQ(f32(p, 0), 5.0f);
  EXPECT_EQ(f32(p, 4), -3.0f);  // cflib sends -pitch
  EXPECT_EQ(f32(p, 8), -20.0f);
  EXPECT_EQ(p.data[12] | (p.data[13] << 8), 40000);
}

TEST(Rpyt, ModelAnglesToPacket) {
  // Forward (+x) needs positive model pitch: nose down, which the legacy frame writes as
  // negative pitch. Counter-clockwise yaw rate goes out negated (the firmware negates it).
  const fw::CrtpPacket p = attitude_setpoint(0.1, 0.2, 0.5, 30000);
  EXPECT_NEAR(f32(p, 0), 5.7296, 1e-3);
  EXPECT_NEAR(f32(p, 4), -11.459, 1e-3);
  EXPECT_NEAR(f32(p, 8), -28.648, 1e-3);
}

TEST(Rpyt, NotifySetpointsStop) {
  const fw::CrtpPacket p = notify_setpoints_stop(100);
  EXPECT_EQ(p.port(), 7);
  EXPECT_EQ(p.channel(), 1);
  ASSERT_EQ(p.size, 5);
  EXPECT_EQ(p.data[0], 0);
  EXPECT_EQ(p.data[1], 100);
}

TEST(Rpyt, ThrustMapsAgreeNearHoverOnly) {
  const ThrustMapConfig firmware{ThrustMap::Firmware, 0.12};
  const ThrustMapConfig authors{ThrustMap::Authors, 0.12};
  // Hover of a 28 g and a 29 g Crazyflie.
  for (double m : {0.028, 0.029}) {
    const double f = m * 9.81;
    const double a = thrust_to_pwm_raw(f, authors), b = thrust_to_pwm_raw(f, firmware);
    EXPECT_NEAR(a / b, 1.0, 0.035) << m;
  }
  // The authors' value for 0.028 kg at hover.
  EXPECT_NEAR(thrust_to_pwm_raw(0.028 * 9.81, authors), 38619, 5);
  // The firmware map is linear: 0.48 N is 4 x 0.12 N, full scale.
  EXPECT_NEAR(thrust_to_pwm_raw(0.48, firmware), 65535, 1e-9);
  // At the ends they part: the square-root map is far lower at full thrust.
  EXPECT_LT(thrust_to_pwm_raw(0.4776, authors), 0.85 * thrust_to_pwm_raw(0.4776, firmware));
  EXPECT_EQ(thrust_to_pwm(1.0, firmware), 60000);  // a legacy setpoint's cap
  EXPECT_EQ(thrust_to_pwm(0.0, authors), 0);       // negative raw value clamps to 0
}

}  // namespace
}  // namespace crazysim::rt::mpc
