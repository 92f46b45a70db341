// `crazysim run FILE [--csv OUT.csv] [--rate HZ] [--log VAR,VAR...] [--radio-csv R.csv]`:
// flies one scenario
// (one variant of a sweep) and writes its telemetry at a chosen rate: the true state of
// every drone plus any firmware log variable by its real name ("stateEstimate.z",
// "ctrltarget.x", "pm.vbat"), read from each drone's log registry, one row per drone
// and sample; `--radio-csv` writes the radio's counters per drone and direction at the end.
// `--plot SIGNAL,... --svg OUT.svg` draws chosen signals (telemetry columns such as x_m,
// z_m, vx_mps, roll_deg, battery_v, or firmware log variables by name) over time, one line
// per drone, as a standalone SVG (runtime/report/telemetry_plot.h).
// Prints the run's verdict as `check` does and exits with the same codes.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/frontend.h"
#include "dsl/names.h"
#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "firmware/stack.h"
#include "runtime/cli/commands.h"
#include "runtime/report/telemetry_csv.h"
#include "runtime/report/telemetry_plot.h"
#include "runtime/report/terminal_text.h"
#include "runtime/sim/simulation.h"
#include "runtime/world/world.h"

namespace crazysim::cli {
namespace {

struct RunArgs {
  std::string file;
  std::string csv_path;
  std::string radio_csv_path;
  std::vector<std::string> log_vars;
  double rate_hz = 100;
  std::string variant;
  std::optional<std::uint64_t> seed;
  int threads = 1;
  bool console = false;
  std::vector<std::string> plot_signals;  // --plot
  std::string svg_path;                   // --svg
};

// The telemetry columns a plot can draw, with their units (the rest are firmware logs).
const std::vector<std::string> kPlotColumns = {"x_m",     "y_m",      "z_m",      "vx_mps",
                                               "vy_mps",  "vz_mps",   "roll_deg", "pitch_deg",
                                               "yaw_deg", "battery_v"};

// ZYX Euler angles (rad) of the body-to-world rotation, as the firmware's stateEstimate
// reports them: roll, pitch, yaw.
Eigen::Vector3d euler_rpy(const Eigen::Quaterniond& q) {
  double roll =
      std::atan2(2 * (q.w() * q.x() + q.y() * q.z()), 1 - 2 * (q.x() * q.x() + q.y() * q.y()));
  double sinp = std::max(-1.0, std::min(1.0, 2 * (q.w() * q.y() - q.z() * q.x())));
  double yaw =
      std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
  return {roll, std::asin(sinp), yaw};
}

// A telemetry column's value (kPlotColumns), or nothing for another name.
std::optional<double> column_value(const std::string& name, const rt::DroneTruth& s) {
  constexpr double kDeg = 180.0 / M_PI;
  const auto& p = s.position_m;
  const auto& v = s.velocity_mps;
  if (name == "x_m") return p.x();
  if (name == "y_m") return p.y();
  if (name == "z_m") return p.z();
  if (name == "vx_mps") return v.x();
  if (name == "vy_mps") return v.y();
  if (name == "vz_mps") return v.z();
  if (name == "roll_deg") return euler_rpy(s.attitude).x() * kDeg;
  if (name == "pitch_deg") return euler_rpy(s.attitude).y() * kDeg;
  if (name == "yaw_deg") return euler_rpy(s.attitude).z() * kDeg;
  if (name == "battery_v") return s.battery_v;
  return std::nullopt;
}

std::string csv_header(const std::vector<std::string>& log_vars) {
  std::string h =
      "time_s,drone,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qx,qy,qz,qw,roll_deg,pitch_deg,yaw_deg,"
      "battery_v,on_ground,crashed";
  for (const auto& v : log_vars) h += "," + rt::report::csv_text(v);
  return h + "\n";
}

std::string csv_row(double t_s, const std::string& name, const rt::DroneTruth& s,
                    const std::vector<std::optional<double>>& logs) {
  using rt::report::csv_number;
  constexpr double kDeg = 180.0 / M_PI;
  const Eigen::Quaterniond& q = s.attitude;
  const Eigen::Vector3d rpy = euler_rpy(q);
  const double roll = rpy.x(), pitch = rpy.y(), yaw = rpy.z();
  std::string row = csv_number(t_s, 3) + "," + rt::report::csv_text(name);
  for (double v : {s.position_m.x(), s.position_m.y(), s.position_m.z(), s.velocity_mps.x(),
                   s.velocity_mps.y(), s.velocity_mps.z(), q.x(), q.y(), q.z(), q.w()})
    row += "," + csv_number(v);
  for (double v : {roll * kDeg, pitch * kDeg, yaw * kDeg}) row += "," + csv_number(v, 4);
  row += "," + csv_number(s.battery_v, 4) + (s.on_ground ? ",1" : ",0") + (s.crashed ? ",1" : ",0");
  for (const auto& v : logs) row += "," + (v ? csv_number(*v) : std::string());
  return row + "\n";
}

ExitCode run(const RunArgs& args) {
  dsl::LoadResult loaded = dsl::load_scenario_file(args.file);
  for (const auto& d : loaded.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
  if (!loaded.ok()) {
    std::printf("%s: ERROR (the scenario has errors)\n", args.file.c_str());
    return 2;
  }
  const dsl::Scenario* chosen = nullptr;
  for (const auto& v : loaded.variants)
    if (args.variant.empty() || v.variant == args.variant) {
      chosen = &v;
      break;
    }
  if (!chosen) {
    std::fprintf(stderr, "crazysim run: %s has no variant '%s'; its variants are:\n",
                 args.file.c_str(), args.variant.c_str());
    for (const auto& v : loaded.variants) std::fprintf(stderr, "  %s\n", v.variant.c_str());
    return 2;
  }
  if (args.variant.empty() && loaded.variants.size() > 1)
    std::fprintf(
        stderr,
        "crazysim run: %s is a sweep of %zu variants; flying '%s' (choose with --variant)\n",
        args.file.c_str(), loaded.variants.size(), chosen->variant.c_str());
  dsl::Scenario scenario = *chosen;
  if (args.seed) scenario.seed = *args.seed;
  if (!(args.rate_hz > 0) || args.rate_hz > 1000) {
    std::fprintf(
        stderr,
        "crazysim run: --rate must be in (0, 1000] Hz (one sample per 1 ms tick at most)\n");
    return 2;
  }
  const dsl::SimTime period = std::max<dsl::SimTime>(
      1000, static_cast<dsl::SimTime>(std::llround(1e6 / args.rate_hz / 1000.0)) * 1000);

  rt::RunOptions options;
  options.threads = std::max(1, args.threads);
  std::vector<std::string> drone_names;
  for (const auto& d : scenario.drones) drone_names.push_back(d.name);
  if (args.console) {
    // TIME DRONE: text, as each line ends (simulated time, s).
    options.on_console = [&drone_names](dsl::SimTime now, int drone, const std::string& line) {
      std::printf("%.3f %s: %s\n", dsl::time_to_seconds(now),
                  drone_names.at(static_cast<std::size_t>(drone)).c_str(), line.c_str());
    };
  }
  rt::Simulation sim(scenario, options);
  for (const auto& d : sim.diagnostics()) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
  if (!sim.ready()) {
    std::printf("%s: ERROR (the scenario cannot be flown)\n", args.file.c_str());
    return 2;
  }
  const int n = sim.drone_count();
  for (const auto& var : args.log_vars) {
    if (n > 0 && !sim.drone(0).log_value(var)) {
      std::vector<std::string> names;
      for (const auto& l : sim.drone(0).registry().logs()) names.push_back(l.group + "." + l.name);
      std::string near = dsl::closest_name(var, names);
      std::fprintf(stderr,
                   "crazysim run: '%s' is not a firmware log variable (%s; "
                   "`crazysim firmware logs` lists them all)\n",
                   var.c_str(),
                   near.empty() ? "use the real name, e.g. stateEstimate.z, ctrltarget.x, pm.vbat"
                                : ("the closest is " + near).c_str());
      return 2;
    }
  }
  // --plot: each signal a telemetry column or a log variable of the drones.
  if (!args.plot_signals.empty() && args.svg_path.empty()) {
    std::fprintf(stderr, "crazysim run: --plot needs --svg FILE, where the plot goes\n");
    return 2;
  }
  if (args.plot_signals.empty() && !args.svg_path.empty()) {
    std::fprintf(stderr, "crazysim run: --svg needs --plot SIGNAL,... (e.g. --plot x_m,z_m)\n");
    return 2;
  }
  for (const auto& sig : args.plot_signals) {
    if (std::find(kPlotColumns.begin(), kPlotColumns.end(), sig) != kPlotColumns.end()) continue;
    if (n > 0 && sim.drone(0).log_value(sig)) continue;
    std::vector<std::string> names = kPlotColumns;
    if (n > 0)
      for (const auto& l : sim.drone(0).registry().logs()) names.push_back(l.group + "." + l.name);
    const std::string near = dsl::closest_name(sig, names);
    std::fprintf(
        stderr,
        "crazysim run: --plot '%s' is neither a telemetry column (%s) nor a firmware "
        "log variable (%s)\n",
        sig.c_str(),
        "x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, roll_deg, pitch_deg, "
        "yaw_deg, battery_v",
        near.empty() ? "`crazysim firmware logs` lists them" : ("the closest is " + near).c_str());
    return 2;
  }
  std::vector<rt::report::TelemetrySeries> plot;
  for (int k = 0; k < n; ++k)
    for (const auto& sig : args.plot_signals)
      plot.push_back({scenario.drones[k].name, sig, {}, {}});
  std::unique_ptr<std::ofstream> csv;
  if (!args.csv_path.empty()) {
    csv = std::make_unique<std::ofstream>(args.csv_path, std::ios::binary | std::ios::trunc);
    if (!*csv) {
      std::fprintf(stderr, "crazysim run: cannot write %s\n", args.csv_path.c_str());
      return 2;
    }
    *csv << csv_header(args.log_vars);
  }
  dsl::SimTime last_sample = -1;
  auto sample = [&] {
    if ((!csv && plot.empty()) || sim.now() == last_sample) return;
    last_sample = sim.now();
    const double t = dsl::time_to_seconds(sim.now());
    const std::size_t signals = args.plot_signals.size();
    for (std::size_t i = 0; i < plot.size(); ++i) {
      const int k = static_cast<int>(i / signals);
      const std::string& sig = args.plot_signals[i % signals];
      std::optional<double> v = column_value(sig, sim.world().truth(k));
      if (!v) v = sim.drone(k).log_value(sig);
      plot[i].t_s.push_back(t);
      plot[i].value.push_back(v ? *v : std::nan(""));
    }
    if (!csv) return;
    for (int k = 0; k < n; ++k) {
      std::vector<std::optional<double>> logs;
      for (const auto& var : args.log_vars) logs.push_back(sim.drone(k).log_value(var));
      *csv << csv_row(t, scenario.drones[k].name, sim.world().truth(k), logs);
    }
  };
  const auto start = std::chrono::steady_clock::now();
  sample();
  for (bool more = true; more;) {
    more = sim.step();
    if (sim.now() % period == 0) sample();
  }
  rt::RunResult result = sim.result();
  // Timing of the flight with its telemetry (the CSV rows are part of what `run` does).
  result.timing.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.timing.rtf = result.timing.wall_s > 0 ? result.sim_time_s / result.timing.wall_s : 0;
  if (csv) {
    csv->close();
    if (!*csv) {
      std::fprintf(stderr, "crazysim run: writing %s failed\n", args.csv_path.c_str());
      return 2;
    }
  }
  if (!args.radio_csv_path.empty()) {
    std::ofstream radio(args.radio_csv_path, std::ios::binary | std::ios::trunc);
    radio << rt::report::radio_csv(result);
    radio.close();
    if (!radio) {
      std::fprintf(stderr, "crazysim run: cannot write %s\n", args.radio_csv_path.c_str());
      return 2;
    }
  }
  if (!plot.empty()) {
    std::string y_label;
    for (const auto& sig : args.plot_signals) y_label += (y_label.empty() ? "" : ", ") + sig;
    std::ofstream svg(args.svg_path, std::ios::binary | std::ios::trunc);
    svg << rt::report::telemetry_svg(
        (scenario.title.empty() ? args.file : scenario.title) +
            (scenario.variant.empty() ? "" : " [" + scenario.variant + "]"),
        y_label, plot);
    svg.close();
    if (!svg) {
      std::fprintf(stderr, "crazysim run: cannot write %s\n", args.svg_path.c_str());
      return 2;
    }
  }
  rt::report::TerminalStyle style;
  style.verbose = true;
  std::fputs(rt::report::run_line(result, style).c_str(), stdout);
  std::fputs(rt::report::detail_lines(result, style).c_str(), stdout);
  if (csv)
    std::printf("telemetry: %s (%d drones at %g Hz)\n", args.csv_path.c_str(), n, 1e6 / period);
  if (!plot.empty())
    std::printf("plot: %s (%zu signal%s of %d drone%s at %g Hz)\n", args.svg_path.c_str(),
                args.plot_signals.size(), args.plot_signals.size() == 1 ? "" : "s", n,
                n == 1 ? "" : "s", 1e6 / period);
  for (const auto& d : result.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
  return result.verdict == rt::Verdict::Error ? 2 : result.verdict == rt::Verdict::Fail ? 1 : 0;
}

}  // namespace

void add_run_command(CLI::App& app, Runner& runner) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Fly one scenario and write its telemetry as CSV");
  cmd->add_option("file", args->file, "Scenario file")->required();
  cmd->add_option("--csv", args->csv_path, "Write telemetry here (one row per drone and sample)");
  cmd->add_option("--log", args->log_vars,
                  "Firmware log variables to add, by real name (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--radio-csv", args->radio_csv_path,
                  "Write the radio's counters here (one row per drone and direction)");
  cmd->add_option("--rate", args->rate_hz, "Telemetry rate, Hz (default 100, at most 1000)");
  cmd->add_option("--variant", args->variant, "Which variant of a sweep to fly");
  cmd->add_option("--seed", args->seed, "Override the scenario's seed");
  cmd->add_option("-j,--jobs", args->threads, "Worker threads for the fleet's partitions");
  cmd->add_option("--plot", args->plot_signals,
                  "Signals to plot over time (comma-separated): x_m, z_m, vx_mps, roll_deg, "
                  "battery_v, ... or firmware log variables by name")
      ->delimiter(',');
  cmd->add_option("--svg", args->svg_path, "Write the --plot chart here (a standalone SVG)");
  cmd->add_flag("--console", args->console,
                "Print every console line of every drone as `TIME DRONE: text` (DEBUG_PRINT)");
  cmd->callback([&runner, args] { runner = [args] { return run(*args); }; });
}

}  // namespace crazysim::cli
