// The traces the STL differential test judges formulas over: a few short simulated runs
// (recorded through RunOptions::on_observe) and hand-made ones with exact ties and
// missing values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "tests/runtime/monitor/stl_reference.h"

namespace crazysim::rt::stl_ref {

struct NamedTrace {
  std::string name;
  Trace trace;  // [tick][drone], ticks 1 ms apart
  std::vector<std::string> drone_names;
  ObservedVariables observed;  // what DroneObservation::values hold
};

// Flies the scenario and keeps every `every`-th tick's observations as consecutive ticks
// of the trace (the semantics only needs ticks; fewer keep the reference fast).
Trace record_run(const dsl::Scenario& scenario, int every);

// Six runs of 3-4 drones, 3-4.5 s each, 1 in `every` ticks kept: an altitude bound
// violated, a nominal flight, a motor fault crash, a kill, a drone that never takes off,
// a lossy radio.
std::vector<NamedTrace> recorded_traces(int every);

// A copy of `base` whose fields the simulation does not fill yet (acceleration, estimate,
// yaw, touchdown speed, latency, loss, firmware variables) get plausible values, with
// NaNs where the semantics has none.
NamedTrace with_filled_fields(const NamedTrace& base, std::uint64_t seed);

// Hand-made traces: dyadic values with exact ties across ticks and drones, flags that
// toggle, NaNs in every signal that may have no value.
std::vector<NamedTrace> synthetic_traces();

}  // namespace crazysim::rt::stl_ref
