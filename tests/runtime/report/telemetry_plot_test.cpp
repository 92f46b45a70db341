#include "runtime/report/telemetry_plot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::rt::report {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = 0; (p = s.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}

TelemetrySeries ramp(const std::string& drone, const std::string& signal, int samples) {
  TelemetrySeries s{drone, signal, {}, {}};
  for (int i = 0; i < samples; ++i) {
    s.t_s.push_back(i * 0.01);
    s.value.push_back(i == 3 ? std::nan("") : i * 0.001);
  }
  return s;
}

// A standalone document: the XML declaration, the chart, the style the report's page would
// give it, one line per series named in the legend.
TEST(TelemetryPlot, AStandaloneSvgWithOneLinePerSeries) {
  const std::string svg =
      telemetry_svg("a flight", "x_m, z_m", {ramp("cf1", "x_m", 100), ramp("cf1", "z_m", 100)});
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ", 0), 0u) << svg;
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("<style>"), std::string::npos);
  EXPECT_NE(svg.find("aria-label=\"a flight\""), std::string::npos);
  EXPECT_NE(svg.find(">time (s)<"), std::string::npos);
  EXPECT_NE(svg.find(">x_m, z_m<"), std::string::npos);
  EXPECT_NE(svg.find(">x_m<"), std::string::npos);  // one drone: the signal names the line
  EXPECT_NE(svg.find(">z_m<"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(TelemetryPlot, SeveralDronesNameTheirLinesAndLongSeriesAreDecimated) {
  const std::string svg =
      telemetry_svg("two", "z_m", {ramp("cf1", "z_m", 100000), ramp("cf2", "z_m", 10)});
  EXPECT_NE(svg.find(">cf1 z_m<"), std::string::npos);
  EXPECT_NE(svg.find(">cf2 z_m<"), std::string::npos);
  EXPECT_LT(svg.size(), 200000u) << "100000 samples drawn as at most 2000 points";
  EXPECT_GE(count(svg, "<polyline"), 2);
}

}  // namespace
}  // namespace crazysim::rt::report
