#include "runtime/world/battery.h"

#include <gtest/gtest.h>

namespace crazysim::rt {
namespace {

TEST(Battery, OpenCircuitVoltageFollowsTheChargeOfALipoCell) {
  EXPECT_DOUBLE_EQ(Battery::open_circuit_voltage(1.0), 4.20);
  EXPECT_NEAR(Battery::open_circuit_voltage(0.5), 3.84, 1e-9);
  EXPECT_DOUBLE_EQ(Battery::open_circuit_voltage(0.0), 3.27);
  for (double c = 0; c < 1; c += 0.01)
    EXPECT_LE(Battery::open_circuit_voltage(c), Battery::open_circuit_voltage(c + 0.01));
}

TEST(Battery, HoverDrawsAboutTwoAmpsSagsAndEmptiesInMinutes) {
  Battery b;
  EXPECT_DOUBLE_EQ(b.voltage_v(), 4.2);  // full and at rest
  const double hover = 0.029 * 9.81 / 4;
  const std::array<double, 4> t = {hover, hover, hover, hover};
  b.step(t, 0.0235, 1e-3);
  EXPECT_GT(b.current_a(), 1.5);
  EXPECT_LT(b.current_a(), 2.5);
  // Sag: the terminal voltage is the open-circuit voltage less R I.
  EXPECT_NEAR(b.voltage_v(), 4.2 - 0.15 * b.current_a(), 1e-3);
  double seconds = 0;
  while (b.charge() > 0.1 && seconds < 3600) {
    b.step(t, 0.0235, 0.1);
    seconds += 0.1;
  }
  EXPECT_GT(seconds, 5 * 60);  // a Crazyflie hovers for about 7 minutes
  EXPECT_LT(seconds, 9 * 60);
  EXPECT_LT(b.voltage_v(), 3.5);  // and the voltage has come down under load
  // Idle: only the electronics.
  b.step({0, 0, 0, 0}, 0.0235, 1e-3);
  EXPECT_NEAR(b.current_a(), 0.1, 1e-3);
}

}  // namespace
}  // namespace crazysim::rt
