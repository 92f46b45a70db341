// What the monitors observe of each drone (runtime/monitor/observation.h), read through
// RunOptions::on_observe: a physics fault at t is seen at t, and every field is filled as
// its comment says (acceleration, yaw, estimate, touchdown, radio, firmware variables).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "runtime/sim/simulation.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

using testing::load;

// Every observation of a run, by time (us), one vector of drones each.
struct Recorded {
  std::map<dsl::SimTime, std::vector<DroneObservation>> at;
  RunResult result;
  const DroneObservation& drone(double t_s, int d) const {
    return at.at(dsl::seconds_to_time(t_s)).at(static_cast<std::size_t>(d));
  }
};

Recorded record(const std::string& text, RunOptions o = {}) {
  Recorded rec;
  o.on_observe = [&rec](dsl::SimTime now, const std::vector<DroneObservation>& drones) {
    EXPECT_EQ(rec.at.count(now), 0u) << "observed twice at " << now;
    rec.at[now] = drones;
  };
  const dsl::Scenario s = load(text);
  rec.result = run_scenario(s, o);
  return rec;
}

TEST(SimulationObserve, AKillAtFourSecondsIsACrashAtFourSeconds) {
  const Recorded rec = record(R"(
scenario "kill at 4 s"
duration 5 s
positioning perfect
fleet cf = line(count: 2, spacing: 1 m)
at 0.5 s: all.takeoff(height: 1 m, duration: 1.5 s)
at 4 s: cf1.kill()
expect not crashed(cf1) during 0 s .. 3.999 s
expect crashed(cf1) during 4 s .. 5 s
)");
  EXPECT_FALSE(rec.drone(3.999, 0).crashed);
  EXPECT_TRUE(rec.drone(3.999, 0).flying);
  EXPECT_TRUE(rec.drone(4.000, 0).crashed);
  EXPECT_FALSE(rec.drone(4.000, 0).flying);
  EXPECT_FALSE(rec.drone(4.000, 1).crashed);
  for (const auto& e : rec.result.expectations)
    EXPECT_EQ(e.verdict, Verdict::Pass) << e.text << " " << e.note;
  int kills = 0;
  for (const auto& e : rec.result.events)
    if (e.kind == "kill") {
      ++kills;
      EXPECT_EQ(e.drone, "cf1");
      EXPECT_DOUBLE_EQ(e.time_s, 4.0);
    }
  EXPECT_EQ(kills, 1);
}

TEST(SimulationObserve, AKillAtTheLastInstantIsSeenAndIsAnEvent) {
  const Recorded rec = record(R"(
scenario "kill at the end"
duration 2 s
drone cf1 at (0, 0, 0) m
at 2 s: cf1.kill()
)");
  EXPECT_FALSE(rec.drone(1.999, 0).crashed);
  EXPECT_TRUE(rec.drone(2.0, 0).crashed);
  ASSERT_EQ(rec.result.events.size(), 1u);
  EXPECT_EQ(rec.result.events[0].kind, "kill");
  EXPECT_DOUBLE_EQ(rec.result.events[0].time_s, 2.0);
}

TEST(SimulationObserve, AKillAtTimeZeroIsACrashAtTimeZero) {
  const Recorded rec = record(R"(
scenario "kill at 0"
duration 0.1 s
drone cf1 at (0, 0, 0) m
at 0 s: cf1.kill()
)");
  EXPECT_TRUE(rec.drone(0, 0).crashed);
}

// The physics flies the same whether the fault is applied at the end of the tick that
// reaches its time or at the start of the next: only what is seen at t changes.
TEST(SimulationObserve, AMotorFaultChangesTheFlightFromTheNextStepOn) {
  const Recorded rec = record(R"(
scenario "motor fault"
duration 3.2 s
positioning perfect
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: cf1.fault(motor: 1, thrust: 0 %)
)");
  // Hovering steadily up to 3 s: then the tilt grows within a few ticks of the fault.
  EXPECT_LT(rec.drone(3.0, 0).tilt_rad, 0.05);
  EXPECT_GT(rec.drone(3.2, 0).tilt_rad, 0.2);
}

TEST(SimulationObserve, AccelerationYawEstimateAndTouchdown) {
  const Recorded rec = record(R"(
scenario "one flight"
duration 8 s
positioning perfect
drone cf1 at (0, 0, 0) m { yaw 90 deg }
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 3 s: cf1.go_to(position: (0, 0, 1) m, yaw: 45 deg, duration: 1.5 s)
at 5 s: cf1.land(duration: 1.5 s)
)");
  ASSERT_FALSE(rec.at.empty());
  // Acceleration: NaN at t = 0, then the change of velocity over the tick exactly.
  EXPECT_TRUE(std::isnan(rec.drone(0, 0).acceleration_mps2.x()));
  const DroneObservation* before = nullptr;
  for (const auto& [t, drones] : rec.at) {
    const DroneObservation& o = drones[0];
    if (before != nullptr) {
      const Eigen::Vector3d expected = (o.velocity_mps - before->velocity_mps) / 1e-3;
      ASSERT_NEAR((o.acceleration_mps2 - expected).norm(), 0, 1e-9) << t;
    }
    before = &o;
    ASSERT_GT(o.yaw_rad, -M_PI);
    ASSERT_LE(o.yaw_rad, M_PI);
  }
  // Hovering: within the controller's tick-to-tick ripple of zero.
  EXPECT_LT(rec.drone(2.5, 0).acceleration_mps2.norm(), 2.0);
  // Yaw: the start's 90 deg, then the go_to's 45 deg.
  EXPECT_NEAR(rec.drone(0.2, 0).yaw_rad, M_PI / 2, 0.02);
  EXPECT_NEAR(rec.drone(4.8, 0).yaw_rad, M_PI / 4, 0.03);
  // The estimate follows the truth (perfect positioning), apart at least somewhat.
  const DroneObservation& hover = rec.drone(2.5, 0);
  EXPECT_NEAR((hover.estimate_m - hover.position_m).norm(), 0, 0.02);
  EXPECT_GT(hover.estimate_m.z(), 0.9);
  EXPECT_NE(hover.estimate_m.z(), hover.position_m.z());  // the firmware's own float
  // Touchdown: none before the landing; at the first contact, the descent speed of that tick
  // or the one before (the larger), then kept. (This landing reaches the floor at about
  // 1.9 m/s: the drone is still some 0.2 m up when the land trajectory ends at z = 0, and
  // drops the rest; below free fall from 1 m, 4.4 m/s.)
  EXPECT_TRUE(std::isnan(rec.drone(5.0, 0).touchdown_speed_mps));
  const DroneObservation* last = nullptr;
  double at_contact = std::nan("");
  for (const auto& [t, drones] : rec.at) {
    if (last && std::isnan(last->touchdown_speed_mps) && !std::isnan(drones[0].touchdown_speed_mps))
      at_contact = std::max(-last->velocity_mps.z(), -drones[0].velocity_mps.z());
    last = &drones[0];
  }
  const double touchdown = rec.drone(8.0, 0).touchdown_speed_mps;
  EXPECT_DOUBLE_EQ(touchdown, at_contact);
  EXPECT_GT(touchdown, 0.0);
  EXPECT_LT(touchdown, 4.4);
}

TEST(SimulationObserve, TouchdownOfAFallIsItsImpactSpeed) {
  const Recorded rec = record(R"(
scenario "fall"
duration 4 s
positioning perfect
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 2.5 s: cf1.kill()
)");
  // Falls from 1 m with its motors off: hits the floor at about sqrt(2 g h) = 4.4 m/s.
  const DroneObservation& end = rec.drone(4.0, 0);
  EXPECT_TRUE(end.crashed);
  EXPECT_NEAR(end.touchdown_speed_mps, 4.4, 0.3);
}

TEST(SimulationObserve, UplinkLatencyAndLoss) {
  const Recorded rec = record(R"(
scenario "radio"
duration 3 s
radio {
  latency constant(20 ms)
  loss 30 %
  retries 0
}
positioning perfect
fleet cf = line(count: 2, spacing: 1 m)
at 0.5 s: all.takeoff(height: 1 m, duration: 1.5 s)
at 1 s: all.hover(velocity: (0, 0, 0) m/s, z: 1 m, rate: 100 Hz, until: 3 s)
)");
  EXPECT_TRUE(std::isnan(rec.drone(0, 0).uplink_latency_s));
  EXPECT_DOUBLE_EQ(rec.drone(0, 0).uplink_loss, 0);
  const DroneObservation& late = rec.drone(2.5, 0);
  EXPECT_NEAR(late.uplink_latency_s, 0.020, 0.0015);  // 20 ms plus the air time
  EXPECT_GT(late.uplink_loss, 0.1);
  EXPECT_LT(late.uplink_loss, 0.5);
  // At the end: the share the run's own counters give.
  for (int d = 0; d < 2; ++d) {
    const LinkStats& up = rec.result.radio.at(static_cast<std::size_t>(d)).uplink;
    EXPECT_DOUBLE_EQ(rec.drone(3.0, d).uplink_loss,
                     static_cast<double>(up.lost) / static_cast<double>(up.sent));
  }
}

TEST(SimulationObserve, FirmwareVariablesByNameParamsReadTheirCurrentValue) {
  RunOptions o;
  o.observe_variables = {{"stateEstimate.z", false},
                         {"stabilizer.controller", true},
                         {"nosuch.variable", false},
                         {"stateEstimateZ.z", false},
                         {"stateEstimate.z", true}};  // a log, not a param
  const Recorded rec = record(R"(
scenario "variables"
duration 3 s
positioning perfect
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
at 2 s: cf1.set "stabilizer.controller" = 2
)",
                              o);
  const DroneObservation& early = rec.drone(1.5, 0);
  ASSERT_EQ(early.values.size(), 5u);
  EXPECT_DOUBLE_EQ(early.values[0], static_cast<float>(early.estimate_m.z()));
  EXPECT_EQ(early.values[1], 1);  // PID
  EXPECT_TRUE(std::isnan(early.values[2]));
  // Compressed: mm, computed when read.
  EXPECT_NEAR(early.values[3], early.estimate_m.z() * 1000, 1.0);
  EXPECT_TRUE(std::isnan(early.values[4]));
  EXPECT_EQ(rec.drone(2.9, 0).values[1], 2);  // the set reached the drone: Mellinger
}

TEST(SimulationObserve, NoVariablesNoValues) {
  const Recorded rec = record(R"(
scenario "nothing read"
duration 0.1 s
drone cf1 at (0, 0, 0) m
)");
  EXPECT_TRUE(rec.drone(0.1, 0).values.empty());
}

// Observing changes nothing of the flight: the same result bytes with or without variables.
TEST(SimulationObserve, SamplingVariablesChangesNothing) {
  const std::string text = R"(
scenario "same"
duration 3 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 1 m, duration: 1.5 s)
expect altitude(cf1) <= 1.2 m
)";
  RunOptions with;
  with.observe_variables = {{"stateEstimateZ.z", false}, {"stabilizer.rtStab", false}};
  const Recorded a = record(text), b = record(text, with);
  ASSERT_EQ(a.result.expectations.size(), 1u);
  EXPECT_EQ(a.result.expectations[0].margin, b.result.expectations[0].margin);
  EXPECT_EQ(a.result.traces[0].z_m, b.result.traces[0].z_m);
}

}  // namespace
}  // namespace crazysim::rt
