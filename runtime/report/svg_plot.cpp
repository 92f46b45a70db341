#include "runtime/report/svg_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/report/markup.h"

namespace crazysim::rt::report {
namespace {

constexpr double kLeft = 58, kRight = 14, kTop = 26, kBottom = 40;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  // Gives a zero-width range some width so that a constant signal still plots.
  void widen() {
    if (empty()) {
      lo = 0;
      hi = 1;
    } else if (hi - lo < 1e-9) {
      double pad = std::max(std::abs(lo) * 0.1, 0.5);
      lo -= pad;
      hi += pad;
    }
  }
};

std::string num(double v) { return short_number(v, 1); }

// Maps data to pixels inside the plot area.
struct Frame {
  double x0, x1, y0, y1;            // data range
  double left, right, top, bottom;  // pixel box
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

std::string svg_open(int w, int h, const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\" role=\"img\" aria-label=\"{}\">\n"
      "<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#fff\"/>\n"
      "<text x=\"{}\" y=\"16\" class=\"ct\" text-anchor=\"middle\">{}</text>\n",
      w, h, w, h, escape_xml(title), w, h, w / 2, escape_xml(title));
}

std::string axes(const Frame& f, const std::vector<double>& xt, const std::vector<double>& yt,
                 const std::string& x_label, const std::string& y_label) {
  std::string s;
  s += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
      "stroke=\"#999\"/>\n",
      f.left, f.top, f.right - f.left, f.bottom - f.top);
  for (double t : xt) {
    if (t < f.x0 - 1e-12 || t > f.x1 + 1e-12) continue;
    double x = f.px(t);
    s += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#eee\"/>"
        "<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"tk\" text-anchor=\"middle\">{}</text>\n",
        x, f.top, x, f.bottom, x, f.bottom + 13, escape_xml(short_number(t, 6)));
  }
  for (double t : yt) {
    if (t < f.y0 - 1e-12 || t > f.y1 + 1e-12) continue;
    double y = f.py(t);
    s += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#eee\"/>"
        "<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"tk\" text-anchor=\"end\">{}</text>\n",
        f.left, y, f.right, y, f.left - 4, y + 4, escape_xml(short_number(t, 6)));
  }
  s +=
      fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"al\" text-anchor=\"middle\">{}</text>\n",
                  (f.left + f.right) / 2, f.bottom + 30, escape_xml(x_label));
  s += fmt::format(
      "<text x=\"14\" y=\"{:.1f}\" class=\"al\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 14 {:.1f})\">{}</text>\n",
      (f.top + f.bottom) / 2, (f.top + f.bottom) / 2, escape_xml(y_label));
  return s;
}

}  // namespace

const char* palette_color(std::size_t i) {
  static const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                         "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return kPalette[i % 10];
}

std::vector<std::size_t> decimate(std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> idx;
  if (n == 0) return idx;
  if (max_points < 2) max_points = 2;
  if (n <= max_points) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t k = 0; k < max_points; ++k) {
    std::size_t i = (k * (n - 1)) / (max_points - 1);
    if (idx.empty() || idx.back() != i) idx.push_back(i);
  }
  return idx;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  double raw = (hi - lo) / target;
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double norm = raw / mag;
  double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + step * 1e-9 && ticks.size() < 50; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

std::string render_line_chart(const LineChart& c) {
  Range xr, yr;
  for (const auto& s : c.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
    }
  }
  bool no_data = xr.empty();
  for (const auto& h : c.hlines) yr.add(h.y);
  xr.widen();
  yr.widen();
  if (!c.equal_aspect) {  // a little headroom
    double pad = (yr.hi - yr.lo) * 0.05;
    yr.lo -= pad;
    yr.hi += pad;
  }
  Frame f{xr.lo, xr.hi, yr.lo, yr.hi, kLeft, c.width_px - kRight, kTop, c.height_px - kBottom};
  if (c.equal_aspect) {
    double sx = (f.x1 - f.x0) / (f.right - f.left), sy = (f.y1 - f.y0) / (f.bottom - f.top);
    double s = std::max(sx, sy) * 1.05;
    double cx = (f.x0 + f.x1) / 2, cy = (f.y0 + f.y1) / 2;
    f.x0 = cx - s * (f.right - f.left) / 2;
    f.x1 = cx + s * (f.right - f.left) / 2;
    f.y0 = cy - s * (f.bottom - f.top) / 2;
    f.y1 = cy + s * (f.bottom - f.top) / 2;
  }
  std::string out = svg_open(c.width_px, c.height_px, c.title);
  out += axes(f, nice_ticks(f.x0, f.x1, 6), nice_ticks(f.y0, f.y1, 5), c.x_label, c.y_label);
  if (no_data)
    out += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"al\" text-anchor=\"middle\">no data</text>\n",
        (f.left + f.right) / 2, (f.top + f.bottom) / 2);
  for (const auto& h : c.hlines) {
    double y = f.py(h.y);
    out += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
        "stroke-dasharray=\"6 3\"/><text x=\"{:.1f}\" y=\"{:.1f}\" class=\"tk\" "
        "text-anchor=\"end\" fill=\"{}\">{}</text>\n",
        f.left, y, f.right, y, h.color, f.right - 4, y - 3, h.color, escape_xml(h.label));
  }
  for (const auto& s : c.series) {
    std::string pts;
    auto flush = [&] {
      if (!pts.empty())
        out += fmt::format(
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{} points=\"{}\"/>\n",
            s.color, s.width_px, s.dashed ? " stroke-dasharray=\"4 3\"" : "", pts);
      pts.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      pts += fmt::format("{}{:.1f},{:.1f}", pts.empty() ? "" : " ", f.px(s.x[i]), f.py(s.y[i]));
    }
    flush();
  }
  if (c.legend) {
    double y = kTop + 12;
    int shown = 0;
    for (const auto& s : c.series) {
      if (s.name.empty()) continue;
      if (shown == 8) {
        out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"tk\">...</text>\n",
                           f.right - 90, y);
        break;
      }
      out += fmt::format(
          "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
          "stroke-width=\"2\"{}/><text x=\"{:.1f}\" y=\"{:.1f}\" class=\"tk\">{}</text>\n",
          f.right - 96, y - 4, f.right - 80, y - 4, s.color,
          s.dashed ? " stroke-dasharray=\"4 3\"" : "", f.right - 76, y, escape_xml(s.name));
      y += 13;
      ++shown;
    }
  }
  return out + "</svg>\n";
}

std::string render_histogram(const Histogram& h) {
  Range yr;
  yr.add(0);
  for (double v : h.counts) yr.add(v);
  if (yr.hi <= 0) yr.hi = 1;
  double x0 = h.bin_start,
         x1 = h.bin_start + h.bin_width * std::max<std::size_t>(h.counts.size(), 1);
  Frame f{x0, x1, 0, yr.hi * 1.05, kLeft, h.width_px - kRight, kTop, h.height_px - kBottom};
  std::string out = svg_open(h.width_px, h.height_px, h.title);
  out += axes(f, nice_ticks(f.x0, f.x1, 6), nice_ticks(f.y0, f.y1, 5), h.x_label, h.y_label);
  if (h.counts.empty())
    out += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"al\" text-anchor=\"middle\">no data</text>\n",
        (f.left + f.right) / 2, (f.top + f.bottom) / 2);
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    if (!(h.counts[i] > 0)) continue;
    double xa = f.px(h.bin_start + h.bin_width * i), xb = f.px(h.bin_start + h.bin_width * (i + 1));
    double yt = f.py(h.counts[i]);
    out += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"><title>{} "
        ".. "
        "{}: {}</title></rect>\n",
        xa, yt, std::max(xb - xa - 1, 0.5), f.bottom - yt, h.color,
        num(h.bin_start + h.bin_width * i), num(h.bin_start + h.bin_width * (i + 1)),
        short_number(h.counts[i], 0));
  }
  return out + "</svg>\n";
}

}  // namespace crazysim::rt::report
