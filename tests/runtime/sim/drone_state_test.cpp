// The per-drone state machine (runtime/sim/drone_state.h): its transitions one by one,
// and, flown, that a killed, tumbled or crashed drone is neither flying nor landed and
// that each crash is an event with its time and drone.
#include "runtime/sim/drone_state.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

DroneFacts ground(bool motors) {
  DroneFacts f;
  f.on_ground = true;
  f.motors_running = motors;
  return f;
}

DroneFacts air() {
  DroneFacts f;
  f.on_ground = false;
  f.motors_running = true;
  f.speed_mps = 0.3;
  return f;
}

// Exactly one of landed, flying and crashed.
void expect_one(const DroneStateMachine& sm) {
  EXPECT_EQ(int(sm.landed()) + int(sm.flying()) + int(sm.crashed()), 1)
      << flight_state_name(sm.state());
}

TEST(DroneState, AFlightGoesIdleTakingOffFlyingLandingLanded) {
  DroneStateMachine sm(true);
  EXPECT_EQ(sm.state(), FlightState::Idle);
  EXPECT_TRUE(sm.landed());
  sm.update(ground(true));
  EXPECT_EQ(sm.state(), FlightState::TakingOff);
  EXPECT_TRUE(sm.flying());
  sm.update(air());
  EXPECT_EQ(sm.state(), FlightState::Flying);
  sm.update(ground(true));
  EXPECT_EQ(sm.state(), FlightState::Landing);
  EXPECT_TRUE(sm.flying());
  expect_one(sm);
  sm.update(ground(false));
  EXPECT_EQ(sm.state(), FlightState::Landed);
  EXPECT_TRUE(sm.landed());
  expect_one(sm);
}

TEST(DroneState, LandedNeedsMotorsIdleUprightAndAtRest) {
  DroneStateMachine sm(true);
  sm.update(ground(true));
  sm.update(air());
  sm.update(ground(true));
  DroneFacts sliding = ground(false);
  sliding.speed_mps = 0.2;
  sm.update(sliding);
  EXPECT_EQ(sm.state(), FlightState::Landing);
  DroneFacts tilted = ground(false);
  tilted.tilt_rad = 0.7;  // 40 deg: not upright, not yet tumbled
  sm.update(tilted);
  EXPECT_EQ(sm.state(), FlightState::Landing);
  sm.update(ground(false));
  EXPECT_EQ(sm.state(), FlightState::Landed);
}

TEST(DroneState, EveryWorldCrashIsFinalAndNeitherFlyingNorLanded) {
  for (CrashCause c : {CrashCause::Impact, CrashCause::Collision, CrashCause::Obstacle,
                       CrashCause::Killed, CrashCause::BrownOut, CrashCause::Numerical}) {
    DroneStateMachine sm(true);
    sm.update(ground(true));
    sm.update(air());
    DroneFacts f = air();
    f.world_crash = c;
    EXPECT_TRUE(sm.update(f)) << crash_cause_name(c);
    EXPECT_EQ(sm.cause(), c);
    // Lying still on the floor, upright, motors idle: still crashed.
    for (int k = 0; k < 10; ++k) {
      DroneFacts rest = ground(false);
      rest.world_crash = c;
      EXPECT_FALSE(sm.update(rest));
    }
    EXPECT_TRUE(sm.crashed()) << crash_cause_name(c);
    EXPECT_FALSE(sm.flying());
    EXPECT_FALSE(sm.landed());
  }
}

TEST(DroneState, ATumbleIsACrashUntilAHandRightsTheDrone) {
  DroneStateMachine sm(true);
  sm.update(ground(true));
  sm.update(air());
  DroneFacts f = air();
  f.firmware_tumbled = true;
  EXPECT_TRUE(sm.update(f));
  EXPECT_EQ(sm.cause(), CrashCause::Tumbled);
  DroneFacts on_side = ground(false);
  on_side.tilt_rad = 1.6;
  sm.update(on_side);
  EXPECT_TRUE(sm.crashed());
  sm.update(ground(false));  // righted, at rest, firmware no longer tumbled
  EXPECT_EQ(sm.state(), FlightState::Landed);
  EXPECT_EQ(sm.cause(), CrashCause::None);
}

TEST(DroneState, LyingOnItsBackAtRestIsATumble) {
  DroneStateMachine sm(true);
  DroneFacts back = ground(false);
  back.tilt_rad = 3.0;
  EXPECT_TRUE(sm.update(back));
  EXPECT_EQ(sm.cause(), CrashCause::Tumbled);
}

TEST(DroneState, ADroneStartingInTheAirIsFlying) {
  DroneStateMachine sm(false);
  EXPECT_EQ(sm.state(), FlightState::Flying);
  expect_one(sm);
}

// Flown: cf1 killed at 2 s, cf2 lands and stops; the kill is an event at its time.
TEST(DroneStateFlown, AKilledDroneIsCrashedNotLandedNotFlying) {
  const RunResult r = testing::fly(R"(
scenario "kill"
duration 7 s
positioning perfect
fleet cf = line(count: 2, spacing: 1 m)
at 0.2 s: all.takeoff(height: 1 m, duration: 1.5 s)
at 2 s: cf1.kill()
at 3 s: cf2.land(duration: 1.5 s)
at 5 s: cf2.stop()
expect crashed(cf1) during 6 s .. 7 s
expect not landed(cf1) during 6 s .. 7 s
expect not flying(cf1) during 6 s .. 7 s
expect landed(cf2) during 6 s .. 7 s
expect not crashed(cf2)
)");
  for (const auto& e : r.expectations) EXPECT_EQ(e.verdict, Verdict::Pass) << e.text << e.note;
  bool kill_event = false;
  for (const auto& e : r.events)
    if (e.kind == "kill") {
      EXPECT_EQ(e.drone, "cf1");
      EXPECT_NEAR(e.time_s, 2.0, 0.01);
      kill_event = true;
    }
  EXPECT_TRUE(kill_event);
}

}  // namespace
}  // namespace crazysim::rt
