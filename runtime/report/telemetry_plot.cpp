#include "runtime/report/telemetry_plot.h"

#include <set>

#include "runtime/report/svg_plot.h"

namespace crazysim::rt::report {

std::string telemetry_svg(const std::string& title, const std::string& y_label,
                          const std::vector<TelemetrySeries>& series) {
  LineChart chart{title, "time (s)", y_label};
  chart.width_px = 720;
  chart.height_px = 320;
  std::set<std::string> drones;
  for (const auto& s : series) drones.insert(s.drone);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const TelemetrySeries& s = series[i];
    Series line(drones.size() > 1 ? s.drone + " " + s.signal : s.signal, {}, {}, palette_color(i));
    for (std::size_t k : decimate(s.t_s.size(), 2000)) {
      line.x.push_back(s.t_s[k]);
      line.y.push_back(s.value[k]);
    }
    chart.series.push_back(std::move(line));
  }
  std::string svg = render_line_chart(chart);
  // The report's chart style, which its page otherwise gives.
  const std::string style =
      "<style>text{font-family:sans-serif}.ct{font-size:13px;font-weight:600}"
      ".tk{font-size:10px;fill:#555}.al{font-size:11px;fill:#333}</style>\n";
  const auto open_end = svg.find(">\n");
  if (open_end != std::string::npos) svg.insert(open_end + 2, style);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + svg;
}

}  // namespace crazysim::rt::report
