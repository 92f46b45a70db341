// Chosen telemetry signals over time as a standalone SVG file (`crazysim run --plot`): one
// line per drone and signal, on the report's charts (runtime/report/svg_plot.h), with the
// style they need outside the HTML report. Pure text out; no script, no external resource.
#pragma once

#include <string>
#include <vector>

namespace crazysim::rt::report {

// One signal of one drone, sampled: t_s[i] -> value[i] (NaN where it has no value).
struct TelemetrySeries {
  std::string drone, signal;
  std::vector<double> t_s, value;
};

// The SVG document: a line chart titled `title`, time (s) along x, `y_label` up, a legend
// naming each series "DRONE SIGNAL" (the signal alone when there is one drone). Long series
// are decimated to what a chart can show (their first and last samples kept).
std::string telemetry_svg(const std::string& title, const std::string& y_label,
                          const std::vector<TelemetrySeries>& series);

}  // namespace crazysim::rt::report
