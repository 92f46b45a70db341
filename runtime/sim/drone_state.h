// One flight state per drone, from its physics and its motors, so that `landed`, `flying`
// and `crashed` never disagree (docs/drone-states.md has the table and the rules):
//
// | state      | when                                                                 |
// |------------|----------------------------------------------------------------------|
// | idle       | on the ground before any flight, motors idle                          |
// | taking_off | motors running, not yet off the ground                                |
// | flying     | off the ground (also with motors stopped: falling)                    |
// | landing    | back on the ground after a flight, motors still running or sliding    |
// | landed     | on the ground after a flight, upright, at rest, motors idle           |
// | crashed    | for good: impact, collision, obstacle, killed, brown_out, numerical   |
// |            | (reported by the world), or tumbled (see below)                       |
// (the state names are those of docs/drone-states.md)
//
// `landed(D)` is idle or landed, `flying(D)` is taking_off, flying or landing, `crashed(D)`
// is crashed: exactly one of them holds at every instant. A drone is tumbled when its
// firmware's supervisor says so (upside down, or tilted past 60 deg for 1 s) or when it lies
// at rest on the ground tilted more than 60 deg; a tumble ends (back to landed) only when
// a hand rights the drone and its firmware is no longer tumbled. Every other crash is final.
#pragma once

#include "runtime/world/crash_cause.h"

namespace crazysim::rt {

enum class FlightState { Idle, TakingOff, Flying, Landing, Landed, Crashed };
const char* flight_state_name(FlightState s);  // "idle", "taking_off", ...

// What one tick shows of a drone.
struct DroneFacts {
  bool on_ground = true;  // a contact with the floor or the top of an obstacle
  double tilt_rad = 0;
  double speed_mps = 0;
  bool motors_running = false;                // any motor PWM above zero
  CrashCause world_crash = CrashCause::None;  // what the world reported
  bool firmware_tumbled = false;              // the supervisor's tumble flag
};

class DroneStateMachine {
 public:
  explicit DroneStateMachine(bool starts_on_ground = true);

  // Advances by one tick; true when the drone just crashed (cause() says why).
  bool update(const DroneFacts& f);

  FlightState state() const { return state_; }
  CrashCause cause() const { return cause_; }
  bool landed() const { return state_ == FlightState::Idle || state_ == FlightState::Landed; }
  bool flying() const {
    return state_ == FlightState::TakingOff || state_ == FlightState::Flying ||
           state_ == FlightState::Landing;
  }
  bool crashed() const { return state_ == FlightState::Crashed; }

  static constexpr double kTumbledTiltRad = 60.0 * 3.14159265358979323846 / 180;
  static constexpr double kUprightTiltRad = 30.0 * 3.14159265358979323846 / 180;
  static constexpr double kAtRestMps = 0.05;

 private:
  FlightState state_;
  CrashCause cause_ = CrashCause::None;
};

}  // namespace crazysim::rt
