// The HTML report (`--report FILE.html`): one self-contained file (inline CSS, inline SVG
// plots drawn from decimated data, one small script, no network). Per run: the verdicts,
// top and side views of every drone's path against its reference, altitude, closest
// separation against its threshold, tracking error, the radio latency histograms (uplink and
// downlink) and counters per drone and fleet, every expectation's margin over time, and a
// replay of the flight (play, pause, scrub).
// A window.onerror hook writes any script error into <pre id="script-errors">; opening
// the file with "#selftest" exercises the replay and writes the outcome into
// <pre id="selftest"> (the headless-browser test reads both back).
#pragma once

#include <string>
#include <vector>

#include "runtime/report/suite_manifest.h"
#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

// Limits that keep a report of a large fleet small and quick to open.
struct HtmlLimits {
  std::size_t max_points = 400;         // per plotted series
  std::size_t max_drones_plotted = 32;  // drones drawn in the per-drone plots
  std::size_t replay_frames = 300;
  std::size_t replay_drones = 256;
  std::size_t max_events_listed = 100;
};

// The whole HTML document, runs in report order; with an incomplete manifest (a signal
// stopped the suite), a banner at the top says so and lists the runs not flown.
std::string html_report(const std::vector<RunResult>& runs, const HtmlLimits& limits = {},
                        const SuiteManifest* suite = nullptr);

}  // namespace crazysim::rt::report
