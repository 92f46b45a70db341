#include "runtime/world/battery.h"

#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "tests/runtime/scenario_fixture.h"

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

TEST(Battery, AnEmptyCellCollapsesUnderAHoverLoad) {
  BatteryConfig c;
  c.initial_charge = 0.02;
  Battery b(c);
  const double hover = 0.029 * 9.81 / 4;
  const std::array<double, 4> t = {hover, hover, hover, hover};
  double seconds = 0, v_at_empty = 0;
  while (b.voltage_v() > 2.0 && seconds < 120) {
    b.step(t, 0.0235, 1e-3);
    seconds += 1e-3;
    if (b.empty() && v_at_empty == 0) v_at_empty = b.voltage_v();
  }
  // 2 % of 250 mAh lasts seconds at 2 A; at the rated empty point the sag is already deep
  // (the resistance has doubled), and the reserve then collapses within seconds.
  EXPECT_GT(v_at_empty, 2.0);
  EXPECT_LT(v_at_empty, 2.9);
  EXPECT_LT(seconds, 30);
  EXPECT_EQ(b.charge(), 0);
  EXPECT_NEAR(b.internal_resistance_ohm(), 0.30, 1e-9);
  // Past the reserve nothing is left, even at rest.
  for (int k = 0; k < 600000 && b.voltage_v() > 0; ++k) b.step(t, 0.0235, 1e-3);
  EXPECT_DOUBLE_EQ(Battery::open_circuit_voltage(-0.03), 0.0);
}

TEST(Battery, ACellStartsAtItsChargeAndCapacityScalesTheFlight) {
  BatteryConfig half;
  half.initial_charge = 0.5;
  EXPECT_NEAR(Battery(half).voltage_v(), 3.84, 1e-9);
  const double hover = 0.029 * 9.81 / 4;
  const std::array<double, 4> t = {hover, hover, hover, hover};
  auto time_to_empty = [&](double capacity_Ah) {
    BatteryConfig c;
    c.capacity_Ah = capacity_Ah;
    Battery b(c);
    double s = 0;
    while (!b.empty() && s < 7200) b.step(t, 0.0235, 0.05), s += 0.05;
    return s;
  };
  EXPECT_NEAR(time_to_empty(0.350) / time_to_empty(0.250), 1.4, 0.02);
}

// Flown: a default drone hovering at 1 m from a full cell holds its altitude for more than
// 5 minutes, then sinks when the cell empties, and browns out; the firmware's pm sees it.
TEST(BatteryFlown, AFullCellHoversFiveToEightMinutesThenTheDroneComesDown) {
  const RunResult r = testing::fly(R"(
scenario "hover to empty"
duration 480 s
positioning perfect
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 2 s)
expect altitude(cf1) >= 0.9 m during 5 s .. 300 s
expect battery(cf1) >= 3.3 V during 5 s .. 300 s
expect eventually altitude(cf1) <= 0.1 m during 300 s .. 480 s
expect crashed(cf1) during 470 s .. 480 s
)");
  for (const auto& e : r.expectations) EXPECT_EQ(e.verdict, Verdict::Pass) << e.text << e.note;
  bool brown_out = false;
  for (const auto& e : r.events)
    if (e.kind == "brown_out") {
      EXPECT_EQ(e.drone, "cf1");
      EXPECT_GT(e.time_s, 5 * 60);
      EXPECT_LT(e.time_s, 8 * 60);
      brown_out = true;
    }
  EXPECT_TRUE(brown_out);
}

TEST(BatteryFlown, ThePowerManagementSeesTheCellEmpty) {
  dsl::Scenario s = testing::load(R"(
scenario "low"
duration 12 s
positioning perfect
drone cf1 at (0, 0, 0) m { battery { charge 3 % } }
at 0.5 s: cf1.takeoff(height: 1 m, duration: 2 s)
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  double low_power_at_s = -1;
  while (sim.step()) {
    const auto state = sim.firmware(0).log_value("pm.state");
    ASSERT_TRUE(state);
    if (*state == 3 && low_power_at_s < 0) low_power_at_s = dsl::time_to_seconds(sim.now());
  }
  // Below pm.lowVoltage (3.2 V) under load for 5 s: lowPower, before the brown-out.
  EXPECT_GT(low_power_at_s, 5);
  EXPECT_LT(*sim.firmware(0).log_value("pm.vbat"), 3.2);
  EXPECT_EQ(*sim.firmware(0).log_value("pm.batteryLevel"), 0);
}

}  // namespace
}  // namespace crazysim::rt
