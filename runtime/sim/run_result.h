// What one run of a scenario produced: verdicts with margins, events, telemetry
// for plots, radio counters, timing. Everything but `timing` is deterministic.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/scenario.h"
#include "runtime/monitor/expectation_result.h"
#include "runtime/radio/link_stats.h"

namespace crazysim::rt {

struct Event {
  double time_s = 0;
  std::string drone;  // "" for fleet-wide events
  std::string kind;   // "crash", "collision", "numerical", "packet_lost", ...
  std::string detail;
};

// Decimated telemetry of one drone, for plots and CSV.
struct DroneTrace {
  std::string name;
  std::vector<double> t_s;
  std::vector<double> x_m, y_m, z_m;              // true position
  std::vector<double> ref_x_m, ref_y_m, ref_z_m;  // reference (NaN when none)
  std::vector<double> tracking_error_m;           // NaN when no reference
};

struct RadioStats {
  std::string drone;
  int radio = 0;               // which radio serves it (runtime/radio/radio.h, place_on_radios)
  LinkStats uplink, downlink;  // ground station -> drone, drone -> ground station
};

// Wall time spent in each stage of the tick (filled when RunOptions::profile_stages).
struct StageTiming {
  double radio_s = 0;     // radio delivery both ways
  double ground_s = 0;    // ground station: timeline, motion capture, streams, MPC
  double firmware_s = 0;  // every drone's stabilizer tick
  double physics_s = 0;   // world step and sensor sampling
  double monitors_s = 0;  // expectations, traces
  double total_s() const { return radio_s + ground_s + firmware_s + physics_s + monitors_s; }
};

struct Timing {
  double wall_s = 0;
  double rtf = 0;  // simulated seconds per wall second
  StageTiming stages;
};

// What one drone printed on its console (CRTP port 0: DEBUG_PRINT of the firmware and its
// app), line by line, stamped with the tick the line ended on.
struct ConsoleLine {
  double time_s = 0;
  std::string text;  // without the newline
};
struct DroneConsole {
  std::string drone;
  std::vector<ConsoleLine> lines;
  std::uint64_t dropped = 0;  // lines past the kept maximum (kMaxConsoleLines)
};
constexpr std::size_t kMaxConsoleLines = 2000;

struct RunResult {
  std::string file;
  std::string title;
  std::string variant;
  std::uint64_t seed = 0;
  Verdict verdict = Verdict::Pass;  // Error if diagnostics or internal trouble
  int drones = 0;
  double sim_time_s = 0;
  std::vector<ExpectationResult> expectations;
  std::vector<Event> events;
  std::vector<dsl::Diagnostic> diagnostics;
  std::vector<DroneTrace> traces;
  std::vector<std::pair<double, double>> separation_trace;  // (t s, closest pair distance m)
  std::optional<double> separation_threshold_m;
  std::vector<RadioStats> radio;
  std::vector<DroneConsole> console;  // the drones that printed, in drone order
  // The world's static geometry, for the reports to draw.
  std::vector<dsl::Obstacle> obstacles;
  std::optional<dsl::Box> room;
  Timing timing;
};

// "file [variant]", or the file alone: how reports and the terminal name a run.
std::string run_label(const RunResult& r);

}  // namespace crazysim::rt
