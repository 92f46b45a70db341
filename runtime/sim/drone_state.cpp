#include "runtime/sim/drone_state.h"

namespace crazysim::rt {

const char* flight_state_name(FlightState s) {
  switch (s) {
    case FlightState::Idle:
      return "idle";
    case FlightState::TakingOff:
      return "taking_off";
    case FlightState::Flying:
      return "flying";
    case FlightState::Landing:
      return "landing";
    case FlightState::Landed:
      return "landed";
    case FlightState::Crashed:
      return "crashed";
  }
  return "?";
}

DroneStateMachine::DroneStateMachine(bool starts_on_ground)
    : state_(starts_on_ground ? FlightState::Idle : FlightState::Flying) {}

bool DroneStateMachine::update(const DroneFacts& f) {
  const bool at_rest = f.speed_mps < kAtRestMps;
  if (state_ == FlightState::Crashed) {
    // Only a tumble ends: righted by a hand, at rest, motors idle, firmware recovered.
    if (cause_ == CrashCause::Tumbled && f.world_crash == CrashCause::None && !f.firmware_tumbled &&
        f.on_ground && at_rest && f.tilt_rad < kUprightTiltRad && !f.motors_running) {
      state_ = FlightState::Landed;
      cause_ = CrashCause::None;
    } else if (cause_ == CrashCause::Tumbled && f.world_crash != CrashCause::None) {
      cause_ = f.world_crash;  // a tumble that ends in a crash for good
    }
    return false;
  }
  CrashCause crash = f.world_crash;
  if (crash == CrashCause::None &&
      (f.firmware_tumbled || (f.on_ground && at_rest && f.tilt_rad > kTumbledTiltRad)))
    crash = CrashCause::Tumbled;
  if (crash != CrashCause::None) {
    state_ = FlightState::Crashed;
    cause_ = crash;
    return true;
  }
  switch (state_) {
    case FlightState::Idle:
    case FlightState::Landed:
      if (f.motors_running)
        state_ = FlightState::TakingOff;
      else if (!f.on_ground)
        state_ = FlightState::Flying;  // lifted or knocked off
      break;
    case FlightState::TakingOff:
      if (!f.on_ground)
        state_ = FlightState::Flying;
      else if (!f.motors_running)
        state_ = FlightState::Idle;  // spun up and stopped
      break;
    case FlightState::Flying:
      if (f.on_ground) state_ = FlightState::Landing;
      break;
    case FlightState::Landing:
      if (!f.on_ground)
        state_ = FlightState::Flying;
      else if (!f.motors_running && at_rest && f.tilt_rad < kUprightTiltRad)
        state_ = FlightState::Landed;
      break;
    case FlightState::Crashed:
      break;
  }
  return false;
}

}  // namespace crazysim::rt
