// The timeline player: at each command's time, acts as the scenario's cflib script
// would. High-level commands, setpoint streams and param writes become the CRTP packets
// cflib sends, one unicast per target drone (or one broadcast when the command says so),
// over the radio. A radio outage acts on the radio at once; the faults that act on the
// physics (motor, battery, kill) are handed to the tick, which applies them before it
// observes that instant (a kill at 4 s: crashed at 4 s).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/scenario.h"
#include "firmware/drone.h"
#include "runtime/ground/setpoint_stream.h"
#include "runtime/radio/radio.h"

namespace crazysim::rt {

// The help for a param the firmware has no writable entry for: "`X` is read-only", or the
// closest real name (`posCtlPid.xkp` -> `posCtlPid.xKp`) when one is close; then `tail`.
std::string unwritable_param_help(const fw::Drone& cf, const std::string& name,
                                  const std::string& tail);
// Why `value` cannot be written to the drone's param `name` (not a whole number for an
// integer param, outside its type's range), as "`stabilizer.controller` is a uint8_t
// param: 300 does not fit ..."; empty when it can, or when the drone has no such param.
std::string param_value_problem(const fw::Drone& cf, const std::string& name, double value);
// The help beside that problem.
extern const char* const kParamValueHelp;

// A fault on the physics (motor, battery or kill) that is due, for drone `drone`.
struct DueFault {
  int drone = 0;
  dsl::Fault fault;
};

class Timeline {
 public:
  // `firmware` gives each drone's param TOC, as a client that downloaded it knows it (with
  // its app's params: the apps are loaded first). A param write to a drone `skip_params`
  // names (its app failed to load: that error is the one to read) is not checked and
  // not sent.
  Timeline(const dsl::Scenario& scenario, const std::vector<std::unique_ptr<fw::Drone>>& firmware,
           const std::function<bool(int drone)>& skip_params = {});

  // Commands this runtime cannot fly, as located errors (empty = all supported).
  const std::vector<dsl::Diagnostic>& unsupported() const { return unsupported_; }

  // Acts on every command due by `now` (time <= now) not yet played, then sends the
  // due setpoints of running streams. Physics faults are left to take_due_faults.
  void fire_due(dsl::SimTime now, Radio& radio);
  // Appends the physics faults due by `now` not yet taken, in timeline order, each once.
  // Its own cursor: the tick takes them at the end of the step that reaches their time,
  // before observing it, while fire_due acts on the radio at the start of the next tick.
  void take_due_faults(dsl::SimTime now, std::vector<DueFault>& faults);

 private:
  void play(const dsl::Command& c, std::size_t index, dsl::SimTime now, Radio& radio);

  const dsl::Scenario& scenario_;
  std::size_t next_ = 0;
  std::size_t next_fault_ = 0;
  SetpointStreams streams_;
  // Param writes, encoded at load against each target's TOC: [command] -> (drone, packet).
  std::vector<std::vector<std::pair<int, fw::CrtpPacket>>> param_writes_;
  std::vector<dsl::Diagnostic> unsupported_;
};

}  // namespace crazysim::rt
