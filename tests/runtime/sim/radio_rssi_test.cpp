// radio.rssi from the simulated link: the strength of each packet the drone receives, by
// its distance from the ground station's radio at the origin.
#include <gtest/gtest.h>

#include "firmware/crazyflie.h"
#include "runtime/radio/radio.h"
#include "runtime/sim/simulation.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

TEST(LinkRssi, LogDistanceFromTheRadio) {
  EXPECT_EQ(link_rssi_minus_dbm(1.0), 40);
  EXPECT_EQ(link_rssi_minus_dbm(10.0), 60);
  EXPECT_EQ(link_rssi_minus_dbm(3.0), 50);  // 40 + 9.54
  EXPECT_EQ(link_rssi_minus_dbm(0.0), 20);  // closer than 0.1 m reads as 0.1 m
  EXPECT_EQ(link_rssi_minus_dbm(1e9), 127);
}

TEST(LinkRssi, EachDroneReportsItsOwnOnceItHearsPackets) {
  dsl::Scenario s = testing::load(R"(
scenario "rssi"
duration 1 s
seed 3
drone near at (0.5, 0, 0) m
drone far at (6, 0, 0) m
drone bare at (2, 0, 0) m { positioning none }
)");
  Simulation sim(s, RunOptions{});
  while (sim.step()) {
  }
  EXPECT_EQ(*sim.firmware(0).log_value("radio.rssi"), 34);  // 40 - 6.02
  EXPECT_EQ(*sim.firmware(1).log_value("radio.rssi"), 56);  // 40 + 15.56
  EXPECT_EQ(*sim.firmware(2).log_value("radio.rssi"), 40);  // no packet: the boot value
}

}  // namespace
}  // namespace crazysim::rt
