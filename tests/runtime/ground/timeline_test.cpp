#include "runtime/ground/timeline.h"

#include <gtest/gtest.h>

#include <tuple>

#include "firmware/crazyflie.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

using testing::at_time;
using testing::fly;
using testing::load;

// The timeline alone, without a simulation: two drones' firmware for their TOCs, a radio.
struct Bench {
  explicit Bench(const dsl::Scenario& s) : scenario(s) {
    for (const auto& d : scenario.drones) {
      fw::PlatformConfig pc;
      pc.name = d.name;
      firmware.push_back(std::make_unique<fw::Crazyflie>(pc));
    }
  }
  // Every uplink packet delivered by `t`: (drone, port, channel).
  std::vector<std::tuple<int, int, int>> delivered(dsl::SimTime t) {
    std::vector<std::tuple<int, int, int>> out;
    radio.deliver_uplink(t, [&](int d, const fw::CrtpPacket& p) {
      out.emplace_back(d, int{p.port()}, int{p.channel()});
    });
    return out;
  }
  dsl::Scenario scenario;
  std::vector<std::unique_ptr<fw::Drone>> firmware;
  Radio radio{{dsl::RadioProfile{}}, std::vector<int>(scenario.drones.size(), 0), 1};
};

TEST(Timeline, PlaysEachCommandAtItsTimeAsThePacketsCflibSends) {
  Bench b(load(R"(
scenario "timeline alone"
duration 3 s
drone cf1 at (0, 0, 0) m
drone cf2 at (1, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 0.5 s: cf2.set "posCtlPid.thrustBase" = 38000
at 1 s: cf2.kill()
at 1 s: cf1.fault(motor: 2, thrust: 50 %)
)"));
  Timeline timeline(b.scenario, b.firmware);
  ASSERT_TRUE(timeline.unsupported().empty());
  std::vector<DueFault> faults;
  timeline.fire_due(dsl::seconds_to_time(0.499), b.radio);
  EXPECT_TRUE(b.delivered(dsl::seconds_to_time(0.6)).empty());
  timeline.fire_due(dsl::seconds_to_time(0.5), b.radio);
  const auto sent = b.delivered(dsl::seconds_to_time(0.6));
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0], std::make_tuple(0, static_cast<int>(fw::CrtpPort::HighLevelCommander), 0));
  EXPECT_EQ(sent[1],
            std::make_tuple(1, static_cast<int>(fw::CrtpPort::Param), 2));  // write by TOC id
  // Physics faults are not the ground station's to apply: the tick takes them, in
  // timeline order, when due; fire_due never hands them out.
  timeline.take_due_faults(dsl::seconds_to_time(0.999), faults);
  EXPECT_TRUE(faults.empty());
  timeline.fire_due(dsl::seconds_to_time(1.0), b.radio);
  timeline.take_due_faults(dsl::seconds_to_time(1.0), faults);
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[0].drone, 1);
  EXPECT_EQ(faults[0].fault.kind, dsl::Fault::Kind::Kill);
  EXPECT_EQ(faults[1].drone, 0);
  EXPECT_EQ(faults[1].fault.kind, dsl::Fault::Kind::Motor);
  EXPECT_EQ(faults[1].fault.motor, 2);
  EXPECT_DOUBLE_EQ(faults[1].fault.thrust_share, 0.5);
  // Taken once only.
  faults.clear();
  timeline.fire_due(dsl::seconds_to_time(2.0), b.radio);
  timeline.take_due_faults(dsl::seconds_to_time(2.0), faults);
  EXPECT_TRUE(faults.empty());
  EXPECT_TRUE(b.delivered(dsl::seconds_to_time(3.0)).empty());
}

// Flies a scenario to its end and returns the simulation, to look into the firmware.
std::unique_ptr<Simulation> fly_sim(const dsl::Scenario& s) {
  auto sim = std::make_unique<Simulation>(s, RunOptions{});
  EXPECT_TRUE(sim->diagnostics().empty());
  while (sim->step()) {
  }
  return sim;
}

TEST(Timeline, SetWritesTheParamOverTheRadio) {
  dsl::Scenario s = load(R"(
scenario "param write"
duration 1 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.set "posCtlPid.thrustBase" = 38000
)");
  auto sim = fly_sim(s);
  EXPECT_DOUBLE_EQ(*sim->firmware(0).param("posCtlPid.thrustBase"), 38000);
}

TEST(Timeline, AnUnknownParamIsALocatedError) {
  dsl::Scenario s = load(R"(
scenario "param write"
duration 1 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.set "posCtlPid.noSuchGain" = 1
)");
  Simulation sim(s, RunOptions{});
  ASSERT_EQ(sim.diagnostics().size(), 1u);
  EXPECT_EQ(sim.diagnostics()[0].where.line, 5);
  EXPECT_NE(sim.diagnostics()[0].message.find("posCtlPid.noSuchGain"), std::string::npos);
}

// Fastest descent (m/s) in the trace between two times, by finite differences.
double fastest_descent(const DroneTrace& tr, double from_s, double to_s) {
  double worst = 0;
  for (std::size_t i = at_time(tr, from_s) + 1; i <= at_time(tr, to_s); ++i)
    worst = std::max(worst, -(tr.z_m[i] - tr.z_m[i - 1]) / (tr.t_s[i] - tr.t_s[i - 1]));
  return worst;
}

TEST(Timeline, AHighLevelCommandAtTheStreamsEndIsObeyed) {
  RunResult r = fly(R"(
scenario "hover stream, then land"
duration 9 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: cf1.hover(velocity: (0.3, 0, 0) m/s, z: 0.6 m, until: 5 s)
at 5 s: cf1.land(duration: 2 s)
)");
  const DroneTrace& tr = r.traces.at(0);
  EXPECT_NEAR(tr.z_m[at_time(tr, 4.9)], 0.6, 0.08);  // the stream's height
  EXPECT_GT(tr.x_m[at_time(tr, 5.0)], 0.3);          // moved forward at 0.3 m/s for 2 s
  // notifySetpointsStop went out before the land in the same tick: a planned descent.
  EXPECT_LT(fastest_descent(tr, 5.0, 8.9), 0.8);
  EXPECT_LT(tr.z_m[at_time(tr, 8.9)], 0.05);
}

TEST(Timeline, WithNothingAfterTheStreamTheIdleCommanderStopsTheMotors) {
  // As on the real firmware: after notifySetpointsStop the high-level commander is idle
  // and pushes null setpoints, so a drone left without a command falls.
  RunResult r = fly(R"(
scenario "hover stream, then nothing"
duration 7 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: cf1.hover(z: 0.8 m, until: 5 s)
at 6 s: cf1.land(duration: 1 s)
)");
  const DroneTrace& tr = r.traces.at(0);
  EXPECT_NEAR(tr.z_m[at_time(tr, 4.9)], 0.8, 0.08);
  EXPECT_LT(tr.z_m[at_time(tr, 5.8)], 0.05);      // on the floor before the late land
  EXPECT_GT(fastest_descent(tr, 5.0, 5.8), 2.0);  // fell, not flown down
}

TEST(Timeline, KillStopsTheMotorsAndTheDroneFalls) {
  RunResult r = fly(R"(
scenario "kill in flight"
duration 5 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: cf1.kill()
)");
  const DroneTrace& tr = r.traces.at(0);
  EXPECT_GT(tr.z_m[at_time(tr, 2.9)], 0.8);
  EXPECT_LT(tr.z_m[at_time(tr, 4.9)], 0.05);
}

TEST(Timeline, AWeakMotorTiltsTheDrone) {
  RunResult r = fly(R"(
scenario "motor fault"
duration 4 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: cf1.fault(motor: 1, thrust: 0 %)
expect tilt(cf1) <= 30 deg
)");
  ASSERT_EQ(r.expectations.size(), 1u);
  EXPECT_EQ(r.expectations[0].verdict, Verdict::Fail);  // a quad cannot fly on three motors
}

}  // namespace
}  // namespace crazysim::rt
