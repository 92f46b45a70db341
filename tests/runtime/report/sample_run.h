// Hand-built run results for the report tests: two drones on a circle, a failed
// separation expectation, an xfail, radio counters and traces.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report::testing {

inline RunResult sample_run(const std::string& file = "scenarios/circle.scn",
                            const std::string& variant = "") {
  RunResult r;
  r.file = file;
  r.title = "two drones on a circle";
  r.variant = variant;
  r.seed = 7;
  r.verdict = Verdict::Fail;
  r.drones = 2;
  r.sim_time_s = 10;
  ExpectationResult sep;
  sep.name = "apart";
  sep.line = 12;
  sep.text = "separation(cf) >= 0.3 m";
  sep.verdict = Verdict::Fail;
  sep.margin = -0.0421234567;
  sep.unit = "m";
  sep.worst_time_s = 4.2;
  sep.worst_drones = {"cf1", "cf2"};
  ExpectationResult alt;
  alt.name = "low";
  alt.line = 13;
  alt.text = "altitude(cf) <= 2 m";
  alt.verdict = Verdict::Pass;
  alt.margin = 0.9;
  alt.unit = "m";
  alt.worst_time_s = 5.0;
  alt.worst_drones = {"cf2"};
  ExpectationResult crash;
  crash.name = "crashes";
  crash.line = 14;
  crash.text = "not crashed(cf) fails";
  crash.verdict = Verdict::XFail;
  crash.must_fail = true;
  crash.worst_time_s = 6.5;
  crash.worst_drones = {"cf1"};
  for (int i = 0; i <= 1000; ++i) {
    double t = i * 0.01;
    sep.margin_trace.push_back({t, 0.2 - 0.25 * std::sin(t * 0.37)});
    alt.margin_trace.push_back({t, 2.0 - std::min(1.0, t * 0.3)});
  }
  r.expectations = {sep, alt, crash};
  r.events = {{6.5, "cf1", "crash", "hit the ground at 2.1 m/s"},
              {7.0, "", "numerical", "x < y & \"z\""}};
  for (int k = 0; k < 2; ++k) {
    DroneTrace d;
    d.name = "cf" + std::to_string(k + 1);
    for (int i = 0; i <= 1000; ++i) {
      double t = i * 0.01, a = 0.75 * t + k * 3.14159;
      d.t_s.push_back(t);
      double ramp = std::min(1.0, t / 2);
      d.x_m.push_back(0.5 * std::cos(a));
      d.y_m.push_back(0.5 * std::sin(a));
      d.z_m.push_back(ramp);
      bool ref = t >= 2;
      d.ref_x_m.push_back(ref ? 0.5 * std::cos(a) + 0.01 : NAN);
      d.ref_y_m.push_back(ref ? 0.5 * std::sin(a) : NAN);
      d.ref_z_m.push_back(ref ? 1.0 : NAN);
      d.tracking_error_m.push_back(ref ? 0.01 + 0.002 * std::sin(t) : NAN);
    }
    r.traces.push_back(std::move(d));
    RadioStats rs;
    rs.drone = "cf" + std::to_string(k + 1);
    rs.radio = k / 2;
    rs.uplink.sent = 1000;
    rs.uplink.delivered = 990;
    rs.uplink.retried = 25;
    rs.uplink.lost = 10;
    rs.uplink.latency_histogram_ms = {0, 5, 200, 400, 250, 100, 30, 5};
    rs.downlink.sent = 3000;
    rs.downlink.delivered = 2997;
    rs.downlink.retried = 40;
    rs.downlink.lost = 2;
    rs.downlink.latency_histogram_ms = {0, 0, 1000, 1500, 497};
    r.radio.push_back(rs);
  }
  for (int i = 0; i <= 1000; ++i)
    r.separation_trace.push_back({i * 0.01, 1.0 - 0.3 * std::sin(i * 0.0037)});
  r.separation_threshold_m = 0.3;
  r.timing.wall_s = 1.234567;
  r.timing.rtf = 8.1;
  return r;
}

// A run whose scenario did not load.
// Three seeds of a sweep ("seed=1".."seed=3") whose expectation "low" is statistical
// (`in 95 % of seeds`); it fails for seed 2, so it fails over the seeds.
inline std::vector<RunResult> seed_sweep_runs(const std::string& file = "scenarios/gust.scn") {
  std::vector<RunResult> runs;
  for (int seed = 1; seed <= 3; ++seed) {
    RunResult r = sample_run(file, "seed=" + std::to_string(seed));
    r.seed = seed;
    r.verdict = Verdict::Pass;
    r.expectations.erase(r.expectations.begin());  // drop the failing "apart"
    ExpectationResult& low = r.expectations[0];
    low.seed_share = 0.95;
    low.margin = seed == 2 ? -0.05 : 0.1 * seed;
    low.verdict = seed == 2 ? Verdict::Fail : Verdict::Pass;
    runs.push_back(r);
  }
  return runs;
}

inline RunResult broken_run(const std::string& file = "scenarios/broken.scn") {
  RunResult r;
  r.file = file;
  r.verdict = Verdict::Error;
  dsl::Diagnostic d;
  d.file = file;
  d.where = {3, 9, 12};
  d.message = "unknown unit 'mx'";
  d.help = "write a length in m, cm or mm";
  d.source_line = "duration 3 mx";
  r.diagnostics.push_back(d);
  return r;
}

}  // namespace crazysim::rt::report::testing
