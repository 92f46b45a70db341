// Setpoint streams of the ground station: a script that sends a setpoint to a drone
// at a fixed rate until a time, then notifySetpointsStop so that the drone's next
// high-level command is obeyed (as a cflib script must). One stream per drone: a new
// stream or a high-level command to that drone ends the running one first.
#pragma once

#include <functional>
#include <vector>

#include "dsl/scenario.h"
#include "firmware/crtp.h"
#include "runtime/radio/radio.h"

namespace crazysim::rt {

class SetpointStreams {
 public:
  // The setpoint to send at time `now` (s since the stream began is now - start).
  using Maker = std::function<fw::CrtpPacket(dsl::SimTime now)>;

  explicit SetpointStreams(int drones) : streams_(drones) {}

  // Starts streaming to `drone` every `period` from `now` until `until` (exclusive).
  void start(dsl::SimTime now, int drone, dsl::SimTime period, dsl::SimTime until, Maker make,
             Radio& radio);
  // Ends the drone's stream now (notifySetpointsStop), if one runs.
  void stop(dsl::SimTime now, int drone, Radio& radio);
  bool active(int drone) const { return streams_[drone].active; }

  // Sends every due setpoint, and ends streams whose time is up.
  void fire_due(dsl::SimTime now, Radio& radio);

 private:
  struct Stream {
    bool active = false;
    dsl::SimTime next = 0, period = 0, until = 0;
    Maker make;
  };
  std::vector<Stream> streams_;
};

}  // namespace crazysim::rt
