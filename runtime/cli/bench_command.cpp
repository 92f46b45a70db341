// `crazysim bench`: flies hovering fleets of several sizes through the same lock-step loop
// as `check` (full firmware at 1 kHz, Simbody physics, radio, motion capture, monitors)
// and prints, per size, the real-time factor, the cost per drone per tick and the share
// of each stage of the tick. `--json FILE` writes the same figures.
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/mpc_bench.h"
#include "runtime/fwbuild/firmware_build.h"
#include "runtime/sim/simulation.h"

namespace crazysim::cli {

namespace {

struct BenchOptions {
  std::string drones = "1,16,64,256,1024";
  double seconds = 0;  // simulated seconds per size; 0 = chosen by size
  std::string json;
  int threads = 0;       // 0 = the number of cores
  bool mpc = false;      // time the ground-station MPC's solves instead
  std::string app;       // also fly each fleet on this app (docs/apps.md), side by side
  std::string firmware;  // also fly each fleet on this crazyflie-firmware checkout
};

// `--mpc`: the MPC's solve time per drone per control step, on the paper's lemniscate flown
// on the MPC's own model (runtime/cli/mpc_bench.h): the paper's horizon (3 s, 20 steps)
// and the authors' later one (1 s, 50 steps).
int run_mpc_bench(const BenchOptions& o) {
  const double seconds = o.seconds > 0 ? o.seconds : 30;
  std::printf(
      "crazysim bench --mpc: one solve per drone per control step (100 Hz), %.0f s of "
      "the lemniscate\n",
      seconds);
  nlohmann::json results = nlohmann::json::array();
  for (auto [steps, horizon] : {std::pair<int, double>{20, 3.0}, {50, 1.0}}) {
    const rt::mpc::MpcBenchResult r = rt::mpc::bench_mpc(steps, horizon, seconds);
    std::printf("%s\n", rt::mpc::format_bench(r).c_str());
    std::fflush(stdout);
    results.push_back({{"steps", r.steps},
                       {"horizon_s", r.horizon_s},
                       {"solves", r.solves},
                       {"median_us", r.median_us},
                       {"p99_us", r.p99_us},
                       {"max_us", r.max_us},
                       {"cpu_median_us", r.cpu_median_us},
                       {"cpu_p99_us", r.cpu_p99_us},
                       {"mean_evals", r.mean_evals},
                       {"rms_error_m", r.rms_error_m}});
  }
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!f) {
      std::fprintf(stderr, "crazysim bench: cannot write %s\n", o.json.c_str());
      return 3;
    }
    f << nlohmann::json{{"mpc", results}}.dump(2) << "\n";
  }
  return 0;
}

// A hovering fleet: a square grid 0.5 m apart (out of each other's downwash), all taking
// off to 0.5 m at 0.2 s and holding there, positioned by motion capture over the radio.
dsl::Scenario hovering_fleet(int n, double seconds, const std::string& app = "",
                             const std::string& firmware = "") {
  dsl::Scenario s;
  s.file = "<bench>";
  s.title = "bench: " + std::to_string(n) + " hovering drones";
  s.duration = dsl::seconds_to_time(seconds);
  s.seed = 1;
  s.radios.emplace_back();
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  dsl::FleetSpec fleet;
  fleet.name = "cf";
  for (int i = 0; i < n; ++i) {
    dsl::DroneSpec d;
    d.name = "cf" + std::to_string(i + 1);
    d.position_m = {0.5 * (i % side), 0.5 * (i / side), 0};
    d.estimator = dsl::EstimatorKind::Kalman;
    if (!app.empty()) d.app = dsl::AppSpec{app, app, "<bench>", {}};
    if (!firmware.empty()) d.firmware = dsl::FirmwareSpec{firmware, firmware, "<bench>", {}};
    s.drones.push_back(d);
    fleet.members.push_back(i);
  }
  s.fleets.push_back(fleet);
  dsl::Command takeoff;
  takeoff.time = dsl::seconds_to_time(0.2);
  takeoff.targets = fleet.members;
  takeoff.body = dsl::Takeoff{0.5, 1.0, std::nullopt};
  s.timeline.push_back(takeoff);
  return s;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

long current_rss_kib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

int run_bench(const BenchOptions& o) {
  if (o.mpc) return run_mpc_bench(o);
  std::vector<int> sizes;
  std::stringstream list(o.drones);
  for (std::string item; std::getline(list, item, ',');) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 1 || v > 100000) {
      std::fprintf(stderr, "crazysim bench: --drones: '%s' is not a fleet size (1..100000)\n",
                   item.c_str());
      return 2;
    }
    sizes.push_back(static_cast<int>(v));
  }
  if (o.seconds < 0) {
    std::fprintf(stderr, "crazysim bench: --seconds must be positive\n");
    return 2;
  }
  const int threads = o.threads > 0
                          ? o.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::printf("crazysim bench: hovering fleets, full firmware at 1 kHz, %d worker thread%s\n",
              threads, threads == 1 ? "" : "s");
  std::printf("%7s %8s %9s %12s %9s %9s %9s %9s %9s %9s %10s\n", "drones", "sim s", "wall s", "RTF",
              "us/dr/tk", "cpu us", "firmware", "physics", "radio", "monitors", "KiB/drone");
  nlohmann::json results = nlohmann::json::array();
  std::string app;
  if (!o.app.empty()) {
    std::error_code ec;
    app = std::filesystem::absolute(o.app, ec).lexically_normal().string();
    std::printf("each size flown twice: on the built-in PID, then every drone on the app %s\n",
                app.c_str());
  }
  std::string firmware;
  if (!o.firmware.empty()) {
    std::error_code ec;
    firmware = std::filesystem::absolute(o.firmware, ec).lexically_normal().string();
    // Built before anything is timed (a cold build is not the flight's cost).
    const rt::fwbuild::FirmwareBuildResult b = rt::fwbuild::build_firmware(firmware);
    if (!b.ok || b.module.empty()) {
      std::fprintf(stderr, "crazysim bench: %s does not build (`crazysim firmware build %s`)\n",
                   firmware.c_str(), firmware.c_str());
      return 2;
    }
    std::printf(
        "each size flown twice: on the built-in stack, then every drone on the checkout %s\n"
        "(the checkout's figures include its drones' boot: about 2.2 s of simulated time "
        "each, before the flight)\n",
        firmware.c_str());
  }
  struct Flight {
    int n;
    std::string app, firmware;
  };
  std::vector<Flight> flights;
  for (int n : sizes) {
    flights.push_back({n, "", ""});
    if (!app.empty()) flights.push_back({n, app, ""});
    if (!firmware.empty()) flights.push_back({n, "", firmware});
  }
  double pid_rtf = 0, pid_cpu_us = 0;
  for (const auto& [n, flight_app, flight_firmware] : flights) {
    // Long enough to be measured, short enough for a fleet of a thousand.
    const double seconds = o.seconds > 0 ? o.seconds : std::clamp(60.0 / n, 2.0, 10.0);
    const dsl::Scenario scenario = hovering_fleet(n, seconds, flight_app, flight_firmware);
    rt::RunOptions options;
    options.threads = threads;
    options.profile_stages = true;
    // Memory: resident size while the fleet flies (sampled at its last tick) over the size
    // before, with the heap's free pages of earlier flights given back first, so that a
    // flight is not credited with memory an earlier one left.
    malloc_trim(0);
    const long rss_before = current_rss_kib();
    long rss_flying = 0;  // sampled once, at the last tick
    const dsl::SimTime last_tick = dsl::seconds_to_time(seconds) - 1000;
    options.after_tick = [&rss_flying, last_tick](dsl::SimTime now) {
      if (now >= last_tick && rss_flying == 0) rss_flying = current_rss_kib();
      return true;
    };
    const double cpu_before = cpu_seconds();
    const rt::RunResult r = rt::run_scenario(scenario, options);
    const double cpu_s = cpu_seconds() - cpu_before;
    if (r.verdict == rt::Verdict::Error) {
      std::fprintf(stderr, "crazysim bench: the %d-drone run failed\n", n);
      for (const auto& d : r.diagnostics) std::fprintf(stderr, "  %s\n", d.message.c_str());
      return 3;
    }
    if (!r.events.empty())
      std::fprintf(stderr,
                   "crazysim bench: %d drones: %zu physics events (the fleet should hover)\n", n,
                   r.events.size());
    const rt::StageTiming& st = r.timing.stages;
    const double staged = st.total_s();
    auto share = [&](double s) { return staged > 0 ? s / staged : 0.0; };
    const double ticks = r.sim_time_s * 1000;
    const double us_per_drone_tick = r.timing.wall_s * 1e6 / (ticks * n);
    // CPU time is what a loaded machine cannot inflate: the cost of the work itself.
    const double cpu_us_per_drone_tick = cpu_s * 1e6 / (ticks * n);
    if (rss_flying == 0) rss_flying = current_rss_kib();  // a run that ended early
    const double kib_per_drone = std::max(0.0, double(rss_flying - rss_before)) / n;
    std::printf("%7d %8.1f %9.2f %11.2fx %9.2f %9.2f %8.1f%% %8.1f%% %8.1f%% %8.1f%% %10.1f%s\n", n,
                r.sim_time_s, r.timing.wall_s, r.timing.rtf, us_per_drone_tick,
                cpu_us_per_drone_tick, 100 * share(st.firmware_s), 100 * share(st.physics_s),
                100 * share(st.radio_s + st.ground_s), 100 * share(st.monitors_s), kib_per_drone,
                !flight_app.empty()        ? "  app"
                : !flight_firmware.empty() ? "  checkout"
                                           : "");
    if (flight_app.empty() && flight_firmware.empty()) {
      pid_rtf = r.timing.rtf;
      pid_cpu_us = cpu_us_per_drone_tick;
    } else if (pid_rtf > 0 && !flight_app.empty()) {
      std::printf("%7d drones: the app flies at %.2fx the real-time factor of the built-in PID\n",
                  n, r.timing.rtf / pid_rtf);
    } else if (pid_rtf > 0) {
      std::printf(
          "%7d drones: the checkout flies at %.2fx the real-time factor of the built-in "
          "stack (%.2fx its CPU per drone and tick)\n",
          n, r.timing.rtf / pid_rtf, cpu_us_per_drone_tick / pid_cpu_us);
    }
    std::fflush(stdout);
    results.push_back({{"drones", n},
                       {"app", flight_app},
                       {"firmware", flight_firmware},
                       {"sim_s", r.sim_time_s},
                       {"wall_s", r.timing.wall_s},
                       {"rtf", r.timing.rtf},
                       {"us_per_drone_tick", us_per_drone_tick},
                       {"cpu_s", cpu_s},
                       {"cpu_us_per_drone_tick", cpu_us_per_drone_tick},
                       {"threads", threads},
                       {"events", r.events.size()},
                       {"share_firmware", share(st.firmware_s)},
                       {"share_physics", share(st.physics_s)},
                       {"share_radio", share(st.radio_s + st.ground_s)},
                       {"share_monitors", share(st.monitors_s)},
                       {"kib_per_drone", kib_per_drone}});
  }
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!f) {
      std::fprintf(stderr, "crazysim bench: cannot write %s\n", o.json.c_str());
      return 3;
    }
    f << nlohmann::json{{"results", results}}.dump(2) << "\n";
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, Runner& run) {
  auto opts = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "Measure speed on hovering fleets of several sizes");
  cmd->add_option("--drones", opts->drones, "Fleet sizes, comma-separated")->capture_default_str();
  cmd->add_option("--seconds", opts->seconds,
                  "Simulated seconds per size (default: 60 / drones, within 2..10)");
  cmd->add_option("--json", opts->json, "Also write the results as JSON to this file");
  cmd->add_option("-j,--jobs", opts->threads, "Worker threads (default: the number of cores)");
  cmd->add_option("--app", opts->app,
                  "Also fly each fleet with every drone on this app folder (side by side)");
  cmd->add_option("--firmware", opts->firmware,
                  "Also fly each fleet with every drone on this crazyflie-firmware checkout, "
                  "side by side with the built-in stack (docs/firmware-in-the-loop.md)");
  cmd->add_flag("--mpc", opts->mpc,
                "Time the ground-station MPC's solves instead (median and p99 per solve)");
  cmd->callback([&run, opts] { run = [opts] { return run_bench(*opts); }; });
}

}  // namespace crazysim::cli
