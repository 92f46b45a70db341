// Small inline-SVG charts for the HTML report: line charts (with an equal-aspect mode
// for paths in space, dashed references and horizontal threshold lines) and histograms.
// Pure text out; no script, no external resource.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace crazysim::rt::report {

// One polyline; NaN in x or y breaks it into pieces.
struct Series {
  Series() = default;
  Series(std::string name_, std::vector<double> x_ = {}, std::vector<double> y_ = {},
         std::string color_ = "#1f77b4", bool dashed_ = false, double width_px_ = 1.5)
      : name(std::move(name_)),
        x(std::move(x_)),
        y(std::move(y_)),
        color(std::move(color_)),
        dashed(dashed_),
        width_px(width_px_) {}
  std::string name;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool dashed = false;
  double width_px = 1.5;
};

// A horizontal line across the plot (a threshold, zero margin).
struct HLine {
  HLine(std::string label_, double y_, std::string color_ = "#d62728")
      : label(std::move(label_)), y(y_), color(std::move(color_)) {}
  std::string label;
  double y = 0;
  std::string color = "#d62728";
};

struct LineChart {
  LineChart(std::string title_, std::string x_label_, std::string y_label_)
      : title(std::move(title_)), x_label(std::move(x_label_)), y_label(std::move(y_label_)) {}
  std::string title, x_label, y_label;
  int width_px = 520, height_px = 240;
  bool equal_aspect = false;  // same metres per pixel on both axes
  bool legend = true;
  std::vector<Series> series;
  std::vector<HLine> hlines;
};

struct Histogram {
  Histogram(std::string title_, std::string x_label_, std::string y_label_)
      : title(std::move(title_)), x_label(std::move(x_label_)), y_label(std::move(y_label_)) {}
  std::string title, x_label, y_label;
  int width_px = 520, height_px = 240;
  double bin_start = 0, bin_width = 1;  // x of bin 0's left edge, width of every bin
  std::vector<double> counts;
  std::string color = "#2ca02c";
};

// The <svg> element of a chart.
std::string render_line_chart(const LineChart& chart);
std::string render_histogram(const Histogram& hist);

// At most `max_points` indices of 0..n-1, evenly spread, always keeping the first and last.
std::vector<std::size_t> decimate(std::size_t n, std::size_t max_points);

// "Nice" tick positions covering [lo, hi] (about `target` of them).
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

// The colour of series number i (a fixed palette of ten).
const char* palette_color(std::size_t i);

}  // namespace crazysim::rt::report
