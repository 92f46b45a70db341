#include "runtime/report/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::rt::report {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = 0; (p = s.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}

TEST(Decimate, KeepsEndsAndBoundsTheCount) {
  EXPECT_TRUE(decimate(0, 10).empty());
  EXPECT_EQ(decimate(3, 10), (std::vector<std::size_t>{0, 1, 2}));
  auto d = decimate(10001, 400);
  EXPECT_LE(d.size(), 400u);
  EXPECT_GE(d.size(), 399u);
  EXPECT_EQ(d.front(), 0u);
  EXPECT_EQ(d.back(), 10000u);
  for (std::size_t i = 1; i < d.size(); ++i) EXPECT_LT(d[i - 1], d[i]);
}

TEST(NiceTicks, RoundNumbersCoveringTheRange) {
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  auto t = nice_ticks(-0.37, 0.81, 5);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), -0.2);
  EXPECT_NEAR(t.back(), 0.8, 1e-12);
  EXPECT_TRUE(nice_ticks(1, 1).empty());
  EXPECT_TRUE(nice_ticks(NAN, 1).empty());
}

TEST(LineChart, DrawsSeriesThresholdsAndBreaksAtNaN) {
  LineChart c{"Altitude <m>", "t (s)", "z (m)"};
  c.series.push_back({"cf1", {0, 1, 2, 3, 4}, {0, 1, NAN, 1, 0}});
  c.series.push_back({"ref", {0, 4}, {1, 1}, "#000", true});
  c.hlines.push_back({"threshold", 0.5});
  std::string svg = render_line_chart(c);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(count(svg, "<polyline"), 3);  // cf1 in two pieces, ref in one
  EXPECT_EQ(count(svg, "stroke-dasharray=\"4 3\" points"), 1);
  EXPECT_NE(svg.find("threshold"), std::string::npos);
  EXPECT_NE(svg.find("Altitude &lt;m&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(LineChart, EmptyOrConstantDataStillRenders) {
  LineChart empty{"nothing", "x", "y"};
  EXPECT_NE(render_line_chart(empty).find("no data"), std::string::npos);
  LineChart flat{"flat", "x", "y"};
  flat.series.push_back({"a", {0, 1}, {2, 2}});
  std::string svg = render_line_chart(flat);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(Histogram, OneBarPerNonEmptyBin) {
  Histogram h{"latency", "ms", "packets"};
  h.counts = {0, 3, 10, 0, 1};
  std::string svg = render_histogram(h);
  EXPECT_EQ(count(svg, "<rect x="), 3 + 2);  // three bars, the background and the plot frame
}

}  // namespace
}  // namespace crazysim::rt::report
