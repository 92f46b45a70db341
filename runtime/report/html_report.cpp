#include "runtime/report/html_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "runtime/report/markup.h"
#include "runtime/report/run_order.h"
#include "runtime/report/seed_statistics.h"
#include "runtime/report/svg_plot.h"
#include "runtime/report/verdict_text.h"

namespace crazysim::rt::report {
namespace {

const char* const kStyle = R"css(
body{font:14px/1.4 system-ui,sans-serif;margin:0 auto;max-width:1120px;padding:12px 20px;color:#222}
h1{font-size:22px}h2{font-size:18px;margin-top:32px;border-top:2px solid #ccc;padding-top:12px}
h3{font-size:15px;margin:18px 0 6px}
table{border-collapse:collapse;margin:6px 0}td,th{border:1px solid #ddd;padding:3px 8px;text-align:left;vertical-align:top}
th{background:#f4f4f4}code{font-size:13px}
.v{display:inline-block;padding:1px 8px;border-radius:3px;color:#fff;font-weight:600}
.v-pass{background:#2a8a3a}.v-fail{background:#c62828}.v-xfail{background:#b06f00}.v-error{background:#6a1b9a}.v-empty{background:#546e7a}
.plots{display:flex;flex-wrap:wrap;gap:10px}.chart{border:1px solid #eee}
.ct{font-size:13px;font-weight:600}.tk{font-size:10px;fill:#555}.al{font-size:11px;fill:#333}
pre{background:#f7f7f7;padding:8px;overflow:auto}#script-errors{color:#b00;background:#fee}
.replay button{font-size:14px;min-width:70px}.replay input{width:360px;vertical-align:middle}
.note{color:#666;font-size:12px}
.seeds a{text-decoration:none;margin:0 2px}.seeds .v{padding:1px 5px;font-weight:400}
)css";

// Collects script errors into the page so a headless browser can read them back.
const char* const kErrorHook = R"js(
window.onerror = function (msg, src, line, col) {
  var p = document.getElementById('script-errors');
  p.hidden = false;
  p.textContent += 'script error: ' + msg + ' (line ' + line + ':' + col + ')\n';
};
window.addEventListener('unhandledrejection', function (e) {
  var p = document.getElementById('script-errors');
  p.hidden = false;
  p.textContent += 'unhandled rejection: ' + e.reason + '\n';
});
)js";

// The replay: dots for every drone over a top view, a fading trail, play/pause and a scrub bar.
const char* const kReplayScript = R"js(
(function () {
  'use strict';
  var NS = 'http://www.w3.org/2000/svg';
  function setup(root) {
    var data = JSON.parse(root.querySelector('script.replay-data').textContent);
    var svg = root.querySelector('svg.replay-view');
    var slider = root.querySelector('input.replay-scrub');
    var button = root.querySelector('button.replay-play');
    var label = root.querySelector('.replay-time');
    var W = +svg.getAttribute('width'), H = +svg.getAttribute('height'), pad = 24;
    var b = data.bounds;
    var s = Math.min((W - 2 * pad) / Math.max(b[1] - b[0], 1e-6), (H - 2 * pad) / Math.max(b[3] - b[2], 1e-6));
    var ox = (W - s * (b[1] - b[0])) / 2, oy = (H - s * (b[3] - b[2])) / 2;
    function px(x) { return ox + (x - b[0]) * s; }
    function py(y) { return H - oy - (y - b[2]) * s; }
    function shape(tag, attrs) {
      var e = document.createElementNS(NS, tag);
      for (var k in attrs) e.setAttribute(k, attrs[k]);
      svg.appendChild(e);
    }
    function rect(b, fill, stroke) {
      shape('rect', { x: px(b[0]), y: py(b[3]), width: (b[1] - b[0]) * s, height: (b[3] - b[2]) * s,
                      fill: fill, stroke: stroke });
    }
    if (data.room && data.room.length === 4) rect(data.room, 'none', '#555');
    (data.boxes || []).forEach(function (b) { rect(b, '#d9d9d9', '#888'); });
    (data.posts || []).forEach(function (p) {
      shape('circle', { cx: px(p[0]), cy: py(p[1]), r: p[2] * s, fill: '#d9d9d9', stroke: '#888' });
    });
    var frames = data.t.length, trailLen = 40, frame = 0, timer = null;
    var items = data.drones.map(function (d) {
      var trail = document.createElementNS(NS, 'polyline');
      trail.setAttribute('fill', 'none');
      trail.setAttribute('stroke', d.color);
      trail.setAttribute('stroke-opacity', '0.5');
      svg.appendChild(trail);
      var dot = document.createElementNS(NS, 'circle');
      dot.setAttribute('fill', d.color);
      var tip = document.createElementNS(NS, 'title');
      tip.textContent = d.name;
      dot.appendChild(tip);
      svg.appendChild(dot);
      return { d: d, trail: trail, dot: dot };
    });
    function valid(v) { return typeof v === 'number' && isFinite(v); }
    function show(k) {
      frame = Math.max(0, Math.min(frames - 1, k | 0));
      slider.value = frame;
      label.textContent = 't = ' + data.t[frame].toFixed(2) + ' s';
      items.forEach(function (it) {
        var d = it.d, pts = [];
        for (var i = Math.max(0, frame - trailLen); i <= frame; i++)
          if (valid(d.x[i]) && valid(d.y[i])) pts.push(px(d.x[i]).toFixed(1) + ',' + py(d.y[i]).toFixed(1));
        it.trail.setAttribute('points', pts.join(' '));
        var x = d.x[frame], y = d.y[frame], z = d.z[frame];
        if (valid(x) && valid(y)) {
          it.dot.setAttribute('cx', px(x).toFixed(1));
          it.dot.setAttribute('cy', py(y).toFixed(1));
          it.dot.setAttribute('r', (3 + 2 * Math.max(0, Math.min(3, valid(z) ? z : 0))).toFixed(1));
          it.dot.removeAttribute('visibility');
        } else {
          it.dot.setAttribute('visibility', 'hidden');
        }
      });
    }
    function pause() {
      if (timer !== null) clearInterval(timer);
      timer = null;
      button.textContent = 'Play';
    }
    function play() {
      if (timer !== null) return;
      if (frame >= frames - 1) show(0);
      button.textContent = 'Pause';
      timer = setInterval(function () {
        if (frame >= frames - 1) { pause(); return; }
        show(frame + 1);
      }, 40);
    }
    button.addEventListener('click', function () { if (timer === null) play(); else pause(); });
    slider.max = frames - 1;
    slider.addEventListener('input', function () { show(+slider.value); });
    show(0);
    return { show: show, play: play, pause: pause, frames: frames, frame: function () { return frame; },
             items: items, playing: function () { return timer !== null; } };
  }
  var replays = [];
  var roots = document.querySelectorAll('.replay');
  for (var i = 0; i < roots.length; i++) replays.push(setup(roots[i]));
  document.body.setAttribute('data-replays', String(replays.length));
  if (location.hash === '#selftest') {
    var out = [];
    replays.forEach(function (r, n) {
      r.play();
      if (!r.playing()) out.push('replay ' + n + ': play did not start');
      r.pause();
      if (r.playing()) out.push('replay ' + n + ': pause did not stop');
      r.show(r.frames - 1);
      if (r.frame() !== r.frames - 1) out.push('replay ' + n + ': scrub to end failed');
      r.items.forEach(function (it) {
        var cx = it.dot.getAttribute('cx');
        if (it.dot.getAttribute('visibility') !== 'hidden' && !isFinite(+cx))
          out.push('replay ' + n + ': ' + it.d.name + ' has no position');
      });
      r.show(0);
    });
    var st = document.getElementById('selftest');
    st.hidden = false;
    st.textContent =
        out.length ? out.join('\n') : 'selftest ok: ' + replays.length + ' replays';
  }
})();
)js";

std::string verdict_badge(Verdict v) {
  return fmt::format("<span class=\"v v-{0}\">{0}</span>", verdict_text(v));
}

std::string margin_text(const ExpectationResult& e) {
  std::string m = e.margin ? short_number(*e.margin, 4) + (e.unit.empty() ? "" : " " + e.unit) : "";
  if (!e.note.empty()) m += (m.empty() ? "" : "; ") + e.note;
  return m.empty() ? "&mdash;" : escape_xml(m);
}

// Values of `v` at the decimated indices.
std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& idx) {
  std::vector<double> out;
  out.reserve(idx.size());
  for (std::size_t i : idx) out.push_back(i < v.size() ? v[i] : NAN);
  return out;
}

bool any_finite(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

std::string expectations_table(const RunResult& r) {
  if (r.expectations.empty()) return "<p class=\"note\">No expectations.</p>\n";
  std::string s =
      "<table "
      "class=\"expectations\"><tr><th>verdict</th><th>name</th><th>line</th><th>expectation</th>"
      "<th>margin</th><th>worst at</th><th>drones</th></tr>\n";
  for (const auto& e : r.expectations) {
    std::string drones;
    for (std::size_t i = 0; i < e.worst_drones.size(); ++i)
      drones += (i ? ", " : "") + escape_xml(e.worst_drones[i]);
    // A statistical expectation's verdict here is this seed's; it is judged over the seeds.
    std::string text = "<code>" + escape_xml(e.text) + "</code>";
    if (e.seed_share)
      text += " <span class=\"note\">" + escape_xml(share_text(*e.seed_share)) +
              ": this seed's outcome, judged in <a href=\"#seed-statistics\">Seed "
              "statistics</a></span>";
    s += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td></tr>\n",
        verdict_badge(e.verdict), escape_xml(e.name), e.line, text, margin_text(e),
        e.worst_time_s ? short_number(*e.worst_time_s, 3) + " s" : "&mdash;", drones);
  }
  return s + "</table>\n";
}

std::string events_table(const RunResult& r, const HtmlLimits& lim) {
  if (r.events.empty()) return "";
  std::string s =
      "<h3>Events</h3>\n<table><tr><th>time</th><th>drone</th><th>kind</th><th>detail</th></tr>\n";
  for (std::size_t i = 0; i < r.events.size() && i < lim.max_events_listed; ++i) {
    const Event& e = r.events[i];
    s += fmt::format("<tr><td>{} s</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                     short_number(e.time_s, 3), escape_xml(e.drone), escape_xml(e.kind),
                     escape_xml(e.detail));
  }
  s += "</table>\n";
  if (r.events.size() > lim.max_events_listed)
    s += fmt::format("<p class=\"note\">{} more events not listed.</p>\n",
                     r.events.size() - lim.max_events_listed);
  return s;
}

// What the drones printed on their consoles, per drone (at most 200 lines each here; the
// JSON report keeps them all).
std::string console_block(const RunResult& r) {
  if (r.console.empty()) return "";
  constexpr std::size_t kShown = 200;
  std::string s = "<h3>Console</h3>\n";
  for (const auto& c : r.console) {
    s += "<details><summary>" + escape_xml(c.drone) + " (" + std::to_string(c.lines.size()) +
         " lines)</summary>\n<pre>";
    for (std::size_t i = 0; i < c.lines.size() && i < kShown; ++i)
      s += short_number(c.lines[i].time_s, 3) + " " + escape_xml(c.lines[i].text) + "\n";
    s += "</pre>";
    const std::size_t hidden = (c.lines.size() > kShown ? c.lines.size() - kShown : 0) + c.dropped;
    if (hidden) s += fmt::format("<p class=\"note\">{} more lines not shown.</p>", hidden);
    s += "</details>\n";
  }
  return s;
}

std::string diagnostics_block(const RunResult& r) {
  if (r.diagnostics.empty()) return "";
  std::string s = "<h3>Diagnostics</h3>\n<pre class=\"diagnostics\">";
  for (const auto& d : r.diagnostics) {
    const char* sev = d.severity == dsl::Diagnostic::Severity::Error     ? "error"
                      : d.severity == dsl::Diagnostic::Severity::Warning ? "warning"
                                                                         : "note";
    s += escape_xml(
        fmt::format("{}:{}:{}: {}: {}\n", d.file, d.where.line, d.where.col, sev, d.message));
    if (!d.source_line.empty()) s += escape_xml("  " + d.source_line + "\n");
    if (!d.help.empty()) s += escape_xml("  help: " + d.help + "\n");
  }
  return s + "</pre>\n";
}

// Per-drone charts: top view, side view, altitude, tracking error.
std::string drone_plots(const RunResult& r, const HtmlLimits& lim) {
  LineChart top{"Top view (x, y)", "x (m)", "y (m)"};
  LineChart side{"Side view (x, z)", "x (m)", "z (m)"};
  LineChart alt{"Altitude", "time (s)", "z (m)"};
  LineChart track{"Tracking error", "time (s)", "error (m)"};
  top.equal_aspect = side.equal_aspect = true;
  bool any_track = false;
  std::size_t n = std::min(r.traces.size(), lim.max_drones_plotted);
  for (std::size_t k = 0; k < n; ++k) {
    const DroneTrace& d = r.traces[k];
    auto idx = decimate(d.t_s.size(), lim.max_points);
    auto t = pick(d.t_s, idx), x = pick(d.x_m, idx), y = pick(d.y_m, idx), z = pick(d.z_m, idx);
    auto rx = pick(d.ref_x_m, idx), ry = pick(d.ref_y_m, idx), rz = pick(d.ref_z_m, idx);
    std::string color = palette_color(k);
    top.series.push_back({d.name, x, y, color});
    side.series.push_back({d.name, x, z, color});
    alt.series.push_back({d.name, t, z, color});
    if (any_finite(rx)) {
      top.series.push_back({"", rx, ry, color, true, 1});
      side.series.push_back({"", rx, rz, color, true, 1});
      alt.series.push_back({"", t, rz, color, true, 1});
    }
    auto err = pick(d.tracking_error_m, idx);
    if (any_finite(err)) {
      any_track = true;
      track.series.push_back({d.name, t, err, color});
    }
  }
  std::string s = "<div class=\"plots\">\n" + render_line_chart(top) + render_line_chart(side) +
                  render_line_chart(alt);
  if (any_track) s += render_line_chart(track);
  s += "</div>\n";
  if (r.traces.size() > n)
    s += fmt::format(
        "<p class=\"note\">Paths of the first {} of {} drones shown (references dashed).</p>\n", n,
        r.traces.size());
  else
    s += "<p class=\"note\">References dashed.</p>\n";
  if (!any_track) s += "<p class=\"note\">No tracking error: no drone followed a reference.</p>\n";
  return s;
}

std::string separation_plot(const RunResult& r, const HtmlLimits& lim) {
  if (r.separation_trace.empty()) return "";
  LineChart c{"Closest separation", "time (s)", "distance (m)"};
  auto idx = decimate(r.separation_trace.size(), lim.max_points);
  Series s{"closest pair"};
  for (std::size_t i : idx) {
    s.x.push_back(r.separation_trace[i].first);
    s.y.push_back(r.separation_trace[i].second);
  }
  c.series.push_back(std::move(s));
  if (r.separation_threshold_m)
    c.hlines.push_back({"threshold " + short_number(*r.separation_threshold_m, 3) + " m",
                        *r.separation_threshold_m});
  return render_line_chart(c);
}

// The fleet's latency histogram of one direction (every drone's buckets summed).
std::vector<double> fleet_histogram(const RunResult& r, LinkStats RadioStats::*dir) {
  std::vector<double> counts;
  for (const auto& rs : r.radio) {
    const auto& h = (rs.*dir).latency_histogram_ms;
    if (counts.size() < h.size()) counts.resize(h.size(), 0);
    for (std::size_t i = 0; i < h.size(); ++i) counts[i] += static_cast<double>(h[i]);
  }
  while (!counts.empty() && counts.back() == 0) counts.pop_back();
  return counts;
}

std::string latency_plot(const RunResult& r, LinkStats RadioStats::*dir, const char* title) {
  const std::vector<double> counts = fleet_histogram(r, dir);
  if (counts.empty()) return "";
  Histogram h{title, "latency (ms)", "packets"};
  // Wide distributions are merged into at most 80 bars.
  std::size_t merge = std::max<std::size_t>(1, (counts.size() + 79) / 80);
  for (std::size_t i = 0; i < counts.size(); i += merge) {
    double sum = 0;
    for (std::size_t k = i; k < i + merge && k < counts.size(); ++k) sum += counts[k];
    h.counts.push_back(sum);
  }
  h.bin_width = static_cast<double>(merge);
  return render_histogram(h);
}

std::string latency_plots(const RunResult& r) {
  if (r.radio.empty()) return "";
  return latency_plot(r, &RadioStats::uplink, "Radio uplink latency") +
         latency_plot(r, &RadioStats::downlink, "Radio downlink latency");
}

// The 1 ms bucket holding quantile q of a histogram: "<1" for bucket 0, "-" when empty.
template <typename Count>
std::string quantile_ms(const std::vector<Count>& h, double q) {
  double total = 0;
  for (Count c : h) total += static_cast<double>(c);
  if (total <= 0) return "&ndash;";
  double seen = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    seen += static_cast<double>(h[i]);
    if (seen >= q * total) return i == 0 ? "&lt;1" : std::to_string(i);
  }
  return std::to_string(h.size() - 1);
}

std::string link_cells(const LinkStats& l, const std::vector<std::uint64_t>& h) {
  return fmt::format("<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>", l.sent,
                     l.delivered, l.retried, l.lost, quantile_ms(h, 0.5), quantile_ms(h, 0.99));
}

void add(LinkStats& total, const LinkStats& l) {
  total.sent += l.sent;
  total.delivered += l.delivered;
  total.retried += l.retried;
  total.lost += l.lost;
  if (total.latency_histogram_ms.size() < l.latency_histogram_ms.size())
    total.latency_histogram_ms.resize(l.latency_histogram_ms.size(), 0);
  for (std::size_t i = 0; i < l.latency_histogram_ms.size(); ++i)
    total.latency_histogram_ms[i] += l.latency_histogram_ms[i];
}

// Per drone (the first max_drones_plotted) and for the whole fleet: packets sent,
// delivered, retried (extra attempts), lost, and the median and 99th percentile latency.
std::string radio_table(const RunResult& r, const HtmlLimits& lim) {
  if (r.radio.empty()) return "";
  LinkStats up, down;
  std::string rows;
  int radios = 0;
  for (std::size_t i = 0; i < r.radio.size(); ++i) {
    const RadioStats& s = r.radio[i];
    add(up, s.uplink);
    add(down, s.downlink);
    radios = std::max(radios, s.radio + 1);
    if (i < lim.max_drones_plotted)
      rows += fmt::format("<tr><td>{}</td><td>{}</td>{}{}</tr>\n", escape_xml(s.drone), s.radio,
                          link_cells(s.uplink, s.uplink.latency_histogram_ms),
                          link_cells(s.downlink, s.downlink.latency_histogram_ms));
  }
  const char* dir_cols =
      "<th>sent</th><th>delivered</th><th>retried</th><th>lost</th><th>p50 ms</th><th>p99 ms</th>";
  std::string s =
      "<table class=\"radio\"><tr><th rowspan=\"2\">drone</th><th rowspan=\"2\">radio</th>"
      "<th colspan=\"6\">uplink (to the drone)</th><th colspan=\"6\">downlink (from the "
      "drone)</th></tr>\n<tr>" +
      std::string(dir_cols) + dir_cols + "</tr>\n" + rows +
      fmt::format("<tr class=\"fleet\"><th>all {}</th><th>{}</th>{}{}</tr></table>\n",
                  r.radio.size(), radios, link_cells(up, up.latency_histogram_ms),
                  link_cells(down, down.latency_histogram_ms));
  if (r.radio.size() > lim.max_drones_plotted)
    s += fmt::format(
        "<p class=\"note\">Radio counters of the first {} of {} drones listed; the "
        "last row sums the whole fleet.</p>\n",
        lim.max_drones_plotted, r.radio.size());
  s += "<p class=\"note\">Retried: extra attempts of acknowledged packets (loss shows up as "
       "latency); lost: dropped after the last retry, or broadcasts not received. Latency in 1 "
       "ms buckets.</p>\n";
  return s;
}

std::string margin_plots(const RunResult& r, const HtmlLimits& lim) {
  if (r.expectations.empty()) return "";
  std::string s = "<h3>Margins over time</h3>\n<div class=\"plots\">\n";
  bool any = false;
  for (const auto& e : r.expectations) {
    if (e.margin_trace.empty()) continue;
    any = true;
    LineChart c{e.name + " (line " + std::to_string(e.line) + ")", "time (s)",
                "margin" + (e.unit.empty() ? std::string() : " (" + e.unit + ")")};
    c.width_px = 360;
    c.height_px = 200;
    c.legend = false;
    Series m{"margin"};
    m.color = e.verdict == Verdict::Pass    ? "#2a8a3a"
              : e.verdict == Verdict::XFail ? "#b06f00"
                                            : "#c62828";
    for (std::size_t i : decimate(e.margin_trace.size(), lim.max_points)) {
      m.x.push_back(e.margin_trace[i].first);
      m.y.push_back(e.margin_trace[i].second);
    }
    c.series.push_back(std::move(m));
    c.hlines.push_back({"0", 0.0, "#555"});
    s += render_line_chart(c);
  }
  s += "</div>\n";
  if (!any) return "<h3>Margins over time</h3>\n<p class=\"note\">No margin traces recorded.</p>\n";
  return s;
}

double round_to(double v, double step) { return std::round(v / step) * step; }

// The replay's data: a common time grid, positions rounded to millimetres.
std::string replay_block(const RunResult& r, const HtmlLimits& lim, std::size_t run_index) {
  if (r.traces.empty() || r.traces.front().t_s.empty()) return "";
  using Json = nlohmann::ordered_json;
  const auto& t_all = r.traces.front().t_s;
  auto idx = decimate(t_all.size(), lim.replay_frames);
  Json data;
  data["t"] = Json::array();
  for (std::size_t i : idx) data["t"].push_back(round_to(t_all[i], 1e-3));
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  data["drones"] = Json::array();
  std::size_t n = std::min(r.traces.size(), lim.replay_drones);
  for (std::size_t k = 0; k < n; ++k) {
    const DroneTrace& d = r.traces[k];
    Json jd;
    jd["name"] = d.name;
    jd["color"] = palette_color(k);
    Json xs = Json::array(), ys = Json::array(), zs = Json::array();
    std::size_t j = 0;  // this drone's sample at or before each frame time
    for (std::size_t i : idx) {
      double t = t_all[i];
      while (j + 1 < d.t_s.size() && d.t_s[j + 1] <= t + 1e-9) ++j;
      auto val = [&](const std::vector<double>& v) -> Json {
        if (j >= v.size() || !std::isfinite(v[j])) return nullptr;
        return round_to(v[j], 1e-3);
      };
      xs.push_back(val(d.x_m));
      ys.push_back(val(d.y_m));
      zs.push_back(val(d.z_m));
      if (j < d.x_m.size() && j < d.y_m.size() && std::isfinite(d.x_m[j]) &&
          std::isfinite(d.y_m[j])) {
        x0 = std::min(x0, d.x_m[j]);
        x1 = std::max(x1, d.x_m[j]);
        y0 = std::min(y0, d.y_m[j]);
        y1 = std::max(y1, d.y_m[j]);
      }
    }
    jd["x"] = std::move(xs);
    jd["y"] = std::move(ys);
    jd["z"] = std::move(zs);
    data["drones"].push_back(std::move(jd));
  }
  if (!(x1 >= x0)) x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  // The room and the obstacles, seen from above: [x0, x1, y0, y1] boxes and [x, y, r] posts.
  Json walls = Json::array(), boxes = Json::array(), posts = Json::array();
  if (r.room) {
    const dsl::Box& b = *r.room;
    walls = {round_to(b.min_m.x, 1e-3), round_to(b.max_m.x, 1e-3), round_to(b.min_m.y, 1e-3),
             round_to(b.max_m.y, 1e-3)};
    x0 = std::min(x0, b.min_m.x), x1 = std::max(x1, b.max_m.x);
    y0 = std::min(y0, b.min_m.y), y1 = std::max(y1, b.max_m.y);
  }
  for (const dsl::Obstacle& o : r.obstacles) {
    if (o.shape == dsl::Obstacle::Shape::Cylinder)
      posts.push_back({round_to(o.cylinder.base_m.x, 1e-3), round_to(o.cylinder.base_m.y, 1e-3),
                       round_to(o.cylinder.radius_m, 1e-3)});
    else
      boxes.push_back({round_to(o.box.min_m.x, 1e-3), round_to(o.box.max_m.x, 1e-3),
                       round_to(o.box.min_m.y, 1e-3), round_to(o.box.max_m.y, 1e-3)});
  }
  data["room"] = std::move(walls);
  data["boxes"] = std::move(boxes);
  data["posts"] = std::move(posts);
  data["bounds"] = {round_to(x0 - 0.3, 1e-3), round_to(x1 + 0.3, 1e-3), round_to(y0 - 0.3, 1e-3),
                    round_to(y1 + 0.3, 1e-3)};
  std::string json = data.dump();
  // Inside <script>, "</" could close the element early.
  for (std::size_t p = 0; (p = json.find("</", p)) != std::string::npos; p += 3)
    json.replace(p, 2, "<\\/");
  std::string s = fmt::format(
      "<h3>Replay</h3>\n<div class=\"replay\" id=\"replay-{}\">\n"
      "<script type=\"application/json\" class=\"replay-data\">{}</script>\n"
      "<div><button type=\"button\" class=\"replay-play\">Play</button> "
      "<input type=\"range\" class=\"replay-scrub\" min=\"0\" max=\"0\" value=\"0\" step=\"1\"> "
      "<span class=\"replay-time\">t = 0 s</span></div>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"replay-view chart\" width=\"520\" "
      "height=\"360\" viewBox=\"0 0 520 360\"><rect width=\"520\" height=\"360\" fill=\"#fcfcff\"/>"
      "</svg>\n",
      run_index, json);
  const std::string geometry =
      r.room || !r.obstacles.empty() ? "; grey: the obstacles, the outline: the room's walls" : "";
  if (r.traces.size() > n)
    s += fmt::format(
        "<p class=\"note\">Replay of the first {} of {} drones (top view; dot size "
        "grows with altitude{}).</p>\n",
        n, r.traces.size(), geometry);
  else
    s += "<p class=\"note\">Top view; dot size grows with altitude" + geometry + ".</p>\n";
  return s + "</div>\n";
}

// Every statistical expectation: its verdict over the seeds, the count, worst and median
// margins, and each seed's outcome linked to its run.
std::string statistics_section(const std::vector<RunResult>& runs,
                               const std::vector<std::size_t>& order,
                               const std::vector<SeedStatistic>& stats) {
  if (stats.empty()) return "";
  std::map<std::pair<std::string, std::string>, std::size_t> anchor;
  for (std::size_t k = 0; k < order.size(); ++k)
    anchor.emplace(std::make_pair(runs[order[k]].file, runs[order[k]].variant), k);
  std::string s =
      "<h2 id=\"seed-statistics\">Seed statistics</h2>\n<p>" +
      [&] {
        int failed = 0;
        for (const auto& st : stats) failed += st.verdict == Verdict::Fail;
        return fmt::format("{} statistical expectation{} over seed sweeps: {} hold, {} fail.",
                           stats.size(), stats.size() == 1 ? "" : "s",
                           static_cast<int>(stats.size()) - failed, failed);
      }() +
      "</p>\n<table class=\"statistics\"><tr>"
      "<th>verdict</th><th>expectation</th><th>seeds</th><th>worst margin</th>"
      "<th>median margin</th></tr>\n";
  for (const auto& st : stats) {
    std::string seeds;
    for (const auto& o : st.outcomes) {
      auto it = anchor.find({st.file, o.variant});
      std::string title = "seed " + std::to_string(o.seed) + ": " + verdict_text(o.verdict) + ", " +
                          margin_phrase(o.margin, st.unit);
      std::string badge = fmt::format("<span class=\"v v-{}\" title=\"{}\">{}</span>",
                                      verdict_text(o.verdict), escape_xml(title), o.seed);
      seeds +=
          it == anchor.end() ? badge : fmt::format("<a href=\"#run-{}\">{}</a>", it->second, badge);
    }
    auto margin_cell = [&](const std::optional<double>& m) {
      return m ? escape_xml(short_number(*m, 4) + (st.unit.empty() ? "" : " " + st.unit))
               : std::string("&mdash;");
    };
    std::string worst = margin_cell(st.worst_margin);
    if (st.worst_seed) worst += " (seed " + std::to_string(*st.worst_seed) + ")";
    // The expectation (where, which group, its text), the counts; then a row of seeds.
    s += fmt::format(
        "<tr><td rowspan=\"2\">{}</td><td><code>{}:{}</code>{} <b>{}</b>: <code>{}</code> "
        "{}{}</td><td>{} of {} ({} needed)</td><td>{}</td><td>{}</td></tr>\n"
        "<tr><td colspan=\"4\" class=\"seeds\">seeds: {}</td></tr>\n",
        verdict_badge(st.verdict), escape_xml(st.file), st.line,
        st.group.empty() ? "" : " [" + escape_xml(st.group) + "]", escape_xml(st.name),
        escape_xml(st.text), st.must_fail ? "fails " : "", escape_xml(share_text(st.share)),
        st.satisfied, st.seeds, st.required, worst, margin_cell(st.median_margin), seeds);
  }
  return s + "</table>\n";
}

std::string run_section(const RunResult& r, const HtmlLimits& lim, std::size_t index) {
  std::string s =
      fmt::format("<section class=\"run\" id=\"run-{}\">\n<h2>{} {}</h2>\n", index,
                  verdict_badge(r.verdict), escape_xml(r.title.empty() ? r.file : r.title));
  s += fmt::format(
      "<table class=\"facts\"><tr><th>file</th><td><code>{}</code></td><th>variant</th><td>{}</td>"
      "<th>seed</th><td>{}</td></tr><tr><th>drones</th><td>{}</td><th>simulated</th><td>{} s</td>"
      "<th>wall time</th><td>{} s ({}&times; real time)</td></tr></table>\n",
      escape_xml(r.file), r.variant.empty() ? "&mdash;" : escape_xml(r.variant), r.seed, r.drones,
      short_number(r.sim_time_s, 3), short_number(r.timing.wall_s, 2),
      short_number(r.timing.rtf, 1));
  s += diagnostics_block(r);
  s += "<h3>Expectations</h3>\n" + expectations_table(r);
  if (!r.traces.empty()) s += "<h3>Flight</h3>\n" + drone_plots(r, lim);
  std::string sep = separation_plot(r, lim), lat = latency_plots(r);
  if (!sep.empty() || !lat.empty())
    s += "<h3>Separation and radio</h3>\n<div class=\"plots\">\n" + sep + lat + "</div>\n" +
         radio_table(r, lim);
  s += margin_plots(r, lim);
  s += replay_block(r, lim, index);
  s += events_table(r, lim);
  s += console_block(r);
  return s + "</section>\n";
}

}  // namespace

std::string html_report(const std::vector<RunResult>& runs, const HtmlLimits& limits,
                        const SuiteManifest* suite) {
  auto order = report_order(runs);
  int counts[5] = {0, 0, 0, 0, 0};
  for (const auto& r : runs) ++counts[static_cast<int>(r.verdict)];
  const std::vector<SeedStatistic> stats = seed_statistics(runs);
  std::string stats_counts;
  if (!stats.empty()) {
    int failed = 0;
    for (const auto& st : stats) failed += st.verdict == Verdict::Fail;
    stats_counts = fmt::format("; {} over seeds: {} pass, {} fail", stats.size(),
                               static_cast<int>(stats.size()) - failed, failed);
  }
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>crazysim report</title>\n<style>" +
      std::string(kStyle) + "</style>\n</head>\n<body>\n" +
      "<pre id=\"script-errors\" hidden></pre>\n<script>" + kErrorHook + "</script>\n" +
      fmt::format(
          "<h1>crazysim {} report</h1>\n<p>{} runs: {} pass, {} fail, {} error{}{}.</p>\n",
          CRAZYSIM_VERSION, runs.size(),
          counts[static_cast<int>(Verdict::Pass)] + counts[static_cast<int>(Verdict::XFail)],
          counts[static_cast<int>(Verdict::Fail)], counts[static_cast<int>(Verdict::Error)],
          counts[static_cast<int>(Verdict::Empty)] > 0
              ? fmt::format(", {} empty (nothing judged)", counts[static_cast<int>(Verdict::Empty)])
              : std::string(),
          stats_counts);
  if (suite && suite->incomplete) {
    std::string list;
    for (const auto& r : suite->not_flown)
      list += (list.empty() ? "" : ", ") +
              escape_xml(r.variant.empty() ? r.file : r.file + " [" + r.variant + "]");
    s += fmt::format(
        "<p id=\"incomplete\" style=\"border:2px solid #b00;padding:.5em;color:#b00\">"
        "<strong>Incomplete</strong>: stopped by {}; {} run{} not flown: {}</p>\n",
        escape_xml(suite->interrupted_by), suite->not_flown.size(),
        suite->not_flown.size() == 1 ? "" : "s", list);
  }
  s += "<table class=\"summary\"><tr><th>verdict</th><th>run</th><th>expectations</th><th>wall "
       "time</th></tr>\n";
  for (std::size_t k = 0; k < order.size(); ++k) {
    const RunResult& r = runs[order[k]];
    int failed = 0;
    for (const auto& e : r.expectations) failed += e.verdict == Verdict::Fail;
    s += fmt::format(
        "<tr><td>{}</td><td><a href=\"#run-{}\">{}</a></td><td>{} of {} hold</td><td>{} "
        "s</td></tr>\n",
        verdict_badge(r.verdict), k, escape_xml(run_label(r)),
        static_cast<int>(r.expectations.size()) - failed, r.expectations.size(),
        short_number(r.timing.wall_s, 2));
  }
  s += "</table>\n";
  s += statistics_section(runs, order, stats);
  s += "<pre id=\"selftest\" hidden></pre>\n";
  for (std::size_t k = 0; k < order.size(); ++k) s += run_section(runs[order[k]], limits, k);
  s += "<script>" + std::string(kReplayScript) + "</script>\n</body>\n</html>\n";
  return s;
}

}  // namespace crazysim::rt::report
