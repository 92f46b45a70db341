// The lock-step loop: one tick = 1 ms of simulated time, run as named stages
// (radio delivery, ground station, firmware, physics, monitors). Deterministic:
// the same scenario and seed give the same result whatever the thread count.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "dsl/scenario.h"
#include "firmware/crtp.h"
#include "runtime/monitor/observation.h"
#include "runtime/sim/run_result.h"

namespace crazysim::fw {
class Crazyflie;
class Drone;
}  // namespace crazysim::fw

namespace crazysim::rt {

class World;
class Radio;

struct RunOptions {
  int threads = 1;       // worker threads for the fleet's partitions
  double timeout_s = 0;  // wall-time bound; 0 = none (only check mode reads the clock)
  // run_scenario stops at its next 100 ms of simulated time once this is true (check's
  // SIGINT/SIGTERM); the caller knows it asked, and drops the result.
  const std::atomic<bool>* cancel = nullptr;
  bool profile_stages = false;  // time each stage into RunResult::timing.stages (bench)
  // Called about every 100 ms of simulated time with (sim s, duration s).
  std::function<void(double, double)> progress;
  // Every observation the monitors judge (t = 0, then the end of every tick), after they
  // judged it: what the expectations saw, for tests and tools.
  std::function<void(dsl::SimTime now, const std::vector<DroneObservation>& drones)> on_observe;
  // The firmware variables to sample into DroneObservation::values; when empty, the ones
  // the scenario's expectations read (none: nothing is sampled, at no cost).
  ObservedVariables observe_variables;

  // Telemetry for plots and CSV (RunResult::traces, separation_trace), 50 samples a second
  // at most: memory that grows with the time flown (about 64 B per drone and sample).
  // serve, which writes no report and runs for as long as it is left, turns it off.
  bool record_traces = true;

  // For `crazysim serve` (check and run leave these alone):
  bool play_timeline = true;  // false: only external clients command the drones
  // Start of every tick, before the radio delivers: external uplink packets go in here.
  std::function<void(dsl::SimTime now, Radio& radio)> before_tick;
  // Every downlink packet the radio delivers to the ground station, in delivery order.
  std::function<void(dsl::SimTime now, int drone, const fw::CrtpPacket& packet)> on_downlink;
  // End of every tick (wall-time pacing); returning false ends the run at `now` (Ctrl-C):
  // the expectations are then judged over the time flown.
  std::function<bool(dsl::SimTime now)> after_tick;
  // Every console line a drone prints (before the radio: none is lost), in drone order.
  std::function<void(dsl::SimTime now, int drone, const std::string& line)> on_console;
  // A fault in an app's code ends its drone, not the run: the drone's flight software is
  // gone (no ticks, no replies, motors off), the fault is an event and, at the end, an
  // error diagnostic at the drone's `app` line. Otherwise it throws apps::AppFault.
  bool contain_app_faults = false;
};

// One scenario being flown, tick by tick. check runs it to the end as fast as it
// can; serve paces the same ticks to wall time and adds external clients.
class Simulation {
 public:
  // The simulation owns or shares its scenario, so any scenario may be passed, a
  // temporary included: a copy (or the moved temporary) is kept, or the shared one
  // (std::invalid_argument when null). Nothing the caller holds is referenced afterwards.
  Simulation(std::shared_ptr<const dsl::Scenario> scenario, const RunOptions& options);
  Simulation(const dsl::Scenario& scenario, const RunOptions& options);
  Simulation(dsl::Scenario&& scenario, const RunOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Errors found before flying (commands the runtime cannot fly); empty = ready.
  const std::vector<dsl::Diagnostic>& diagnostics() const;
  // True when no diagnostic is an error (warnings do not stop a run).
  bool ready() const;

  // Advances one tick; false once the scenario's duration is reached (or after_tick
  // asked to stop).
  bool step();
  dsl::SimTime now() const;
  int drone_count() const;

  const World& world() const;
  // A drone on crazysim's re-implementation (std::logic_error for one on a checkout).
  fw::Crazyflie& firmware(int drone);
  // Any drone's flight software (the re-implementation or a checkout).
  fw::Drone& drone(int drone);

  // The result so far (final after the last step), with timing filled by the caller.
  RunResult result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Flies a whole scenario and returns its result (timing included).
RunResult run_scenario(const dsl::Scenario& scenario, const RunOptions& options);

}  // namespace crazysim::rt
