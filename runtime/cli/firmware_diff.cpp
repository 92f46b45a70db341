// `crazysim firmware diff FILE.scn --against DIR`: flies the scenario twice in lock step,
// once with every drone on crazysim's re-implementation (any `firmware` line ignored) and
// once with every drone on the checkout DIR (same seed, same world, same sensors), samples
// log variables of every drone after every 1 ms tick, and prints per variable the max and
// rms difference and the first time it exceeded its tolerance; also the distance between
// the two flights' true positions. `--json` prints the report as one JSON object.
// Exit: 0 every judged variable within its tolerance, 1 one exceeds it, 2 errors (the
// scenario does not load, the checkout does not build or boot: their located errors).
// docs/firmware-fidelity.md documents the defaults and what the differences measured are.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dsl/frontend.h"
#include "dsl/names.h"
#include "firmware/drone.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/diff_statistics.h"
#include "runtime/sim/simulation.h"
#include "runtime/world/world.h"

namespace crazysim::cli {
namespace {

// The default set: names both the re-implementation's and the release's TOC have.
const char* const kDefaultVariables[] = {
    "stateEstimate.x",
    "stateEstimate.y",
    "stateEstimate.z",
    "stateEstimate.vx",
    "stateEstimate.vy",
    "stateEstimate.vz",
    "stateEstimate.roll",
    "stateEstimate.pitch",
    "stateEstimate.yaw",
    "ctrltarget.x",
    "ctrltarget.y",
    "ctrltarget.z",
    "ctrltarget.vx",
    "ctrltarget.vy",
    "ctrltarget.vz",
    "controller.cmd_thrust",
    "controller.cmd_roll",
    "controller.cmd_pitch",
    "controller.cmd_yaw",
    "motor.m1",
    "motor.m2",
    "motor.m3",
    "motor.m4",
    "supervisor.info",
};
constexpr const char* kTruthName = "truth.position";

// The default tolerance of a variable: by name for the unitless ones, else by unit (the
// re-implementation's TOC unit). None: reported, not judged.
std::optional<double> default_tolerance(const std::string& name, const std::string& unit) {
  if (name == kTruthName) return 0.05;
  if (name == "supervisor.info") return 0;  // bits: any differing state bit
  if (name == "controller.cmd_roll" || name == "controller.cmd_pitch" ||
      name == "controller.cmd_yaw")
    return 5000;  // attitude-rate PID output counts (int16 range)
  if (unit == "m") return 0.05;
  if (unit == "m/s") return 0.1;
  if (unit == "deg") return 2;
  if (unit == "deg/s") return 20;
  if (unit == "PWM") return 5000;  // of 65535
  if (unit == "V") return 0.05;
  return std::nullopt;
}

DiffKind kind_of(const std::string& name, const std::string& unit) {
  if (name == "supervisor.info") return DiffKind::BitField;
  if (unit == "deg") return DiffKind::Angle;
  return DiffKind::Plain;
}

struct DiffArgs {
  std::string file, against;
  std::string config;            // --config: the checkout's defconfig for every drone
  std::vector<std::string> set;  // --set CONFIG_X=V, after it
  std::vector<std::string> logs, tolerances;
  bool json = false;
  std::string csv;  // every sample of both runs, for plots
  double from_s = 0, until_s = std::numeric_limits<double>::infinity();  // judged window
};

// One compared variable of one drone.
struct Compared {
  std::string name, unit;
  std::optional<double> tolerance;
  std::string missing;  // "", "built-in", "checkout" or "both"
  fw::Drone::VariableHandle a, b;
  DiffAccumulator acc;
};

std::string resolve_handle(const fw::Drone& d, const std::string& name,
                           fw::Drone::VariableHandle& h) {
  h = d.find_variable(name, false);
  if (!h.ptr) h = d.find_variable(name, true);
  return h.ptr ? "" : "missing";
}

std::string num(double v) {
  if (std::isinf(v)) return "inf";
  if (v == 0) return "0";
  const double a = std::fabs(v);
  if (a >= 100) return fmt::format("{:.0f}", v);
  if (a >= 1) return fmt::format("{:.3f}", v);
  return fmt::format("{:.3g}", v);
}

void print_errors(const std::vector<dsl::Diagnostic>& ds) {
  for (const auto& d : ds) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
}

int run_diff(const DiffArgs& args) {
  dsl::LoadResult loaded = dsl::load_scenario_file(args.file);
  if (!loaded.ok()) {
    for (const auto& d : loaded.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
    std::fprintf(stderr, "crazysim firmware diff: %s has errors\n", args.file.c_str());
    return 2;
  }
  std::error_code ec;
  const std::string dir = std::filesystem::absolute(args.against, ec).lexically_normal().string();
  if (!std::filesystem::exists(std::filesystem::path(dir) / "src" / "modules", ec)) {
    std::fprintf(stderr,
                 "crazysim firmware diff: %s is not a crazyflie-firmware checkout (no "
                 "src/modules)\n",
                 args.against.c_str());
    return 2;
  }
  if (loaded.variants.size() > 1)
    std::fprintf(stderr, "crazysim firmware diff: %s has %zu variants; comparing the first\n",
                 args.file.c_str(), loaded.variants.size());
  dsl::Scenario builtin = loaded.variants.front();
  dsl::Scenario checkout = builtin;
  for (auto& d : builtin.drones) {
    d.firmware.reset();
    d.firmware_config = {};  // configures a checkout only
  }
  std::string config = args.config;
  if (!config.empty() && std::filesystem::is_regular_file(config, ec))
    config = std::filesystem::absolute(config, ec).lexically_normal().string();
  for (const auto& x : args.set) {
    if (x.rfind("CONFIG_", 0) != 0 || x.find('=') == std::string::npos) {
      std::fprintf(stderr, "crazysim firmware diff: --set %s: expected CONFIG_NAME=VALUE\n",
                   x.c_str());
      return 2;
    }
  }
  for (auto& d : checkout.drones) {
    if (!args.config.empty() || !args.set.empty()) {
      d.firmware_config = {};
      d.firmware_config.config = config;
      d.firmware_config.set = args.set;
      d.firmware_config.file = checkout.file;
    }
    dsl::FirmwareSpec f;
    f.path = dir;
    f.written = args.against;
    f.file = checkout.file;
    f.where = d.where;
    d.firmware = f;
  }

  // Tolerances given on the command line.
  std::map<std::string, double> given;
  for (const auto& t : args.tolerances) {
    const auto eq = t.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0 : std::strtod(t.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || end == t.c_str() + eq + 1 || *end != '\0' ||
        !(v >= 0)) {
      std::fprintf(stderr,
                   "crazysim firmware diff: --tolerance %s: expected NAME=VALUE (a number >= 0 "
                   "in the variable's unit)\n",
                   t.c_str());
      return 2;
    }
    given[t.substr(0, eq)] = v;
  }
  std::vector<std::string> names(std::begin(kDefaultVariables), std::end(kDefaultVariables));
  for (const auto& l : args.logs)
    if (std::find(names.begin(), names.end(), l) == names.end()) names.push_back(l);
  for (const auto& [n, v] : given) {
    if (n != kTruthName && std::find(names.begin(), names.end(), n) == names.end()) {
      std::fprintf(stderr,
                   "crazysim firmware diff: --tolerance %s: not a compared variable (add it "
                   "with --log %s)\n",
                   n.c_str(), n.c_str());
      return 2;
    }
  }

  rt::RunOptions options;
  options.threads = 1;
  rt::Simulation a(builtin, options);
  if (!a.ready()) {
    print_errors(a.diagnostics());
    std::fprintf(stderr, "crazysim firmware diff: %s cannot fly on the built-in stack\n",
                 args.file.c_str());
    return 2;
  }
  rt::Simulation b(checkout, options);
  if (!b.ready()) {
    print_errors(b.diagnostics());
    std::fprintf(stderr, "crazysim firmware diff: %s cannot fly on the checkout %s\n",
                 args.file.c_str(), dir.c_str());
    return 2;
  }

  const int drones = a.drone_count();
  std::vector<std::vector<Compared>> compared(static_cast<std::size_t>(drones));
  for (int i = 0; i < drones; ++i) {
    auto& list = compared[static_cast<std::size_t>(i)];
    const fw::Registry& reg = a.drone(i).registry();
    Compared truth;
    truth.name = kTruthName;
    truth.unit = "m";
    list.push_back(std::move(truth));
    for (const auto& n : names) {
      Compared c;
      c.name = n;
      const int k = reg.find_log(n);
      if (k >= 0) c.unit = reg.logs()[static_cast<std::size_t>(k)].unit;
      const bool ma = !resolve_handle(a.drone(i), n, c.a).empty();
      const bool mb = !resolve_handle(b.drone(i), n, c.b).empty();
      c.missing = ma && mb ? "both" : ma ? "built-in" : mb ? "checkout" : "";
      list.push_back(std::move(c));
    }
    for (auto& c : list) {
      auto g = given.find(c.name);
      c.tolerance =
          g != given.end() ? std::optional<double>(g->second) : default_tolerance(c.name, c.unit);
      // Not judged: accumulate with an infinite tolerance (never above).
      c.acc = DiffAccumulator(kind_of(c.name, c.unit),
                              c.tolerance ? *c.tolerance : std::numeric_limits<double>::infinity());
    }
  }
  for (const auto& l : args.logs) {
    if (compared.empty()) break;
    for (const auto& c : compared[0])
      if (c.name == l && c.missing == "both") {
        std::vector<std::string> all;
        for (const auto& e : a.drone(0).registry().logs()) all.push_back(e.full_name());
        const std::string near = dsl::closest_name(l, all);
        std::fprintf(stderr,
                     "crazysim firmware diff: --log %s: neither firmware has this log "
                     "variable%s\n",
                     l.c_str(), near.empty() ? "" : (" (the closest is " + near + ")").c_str());
        return 2;
      }
  }

  // Each checkout drone's clock at t = 0: it booted at rest before the flight.
  std::vector<std::uint32_t> boot_ms;
  for (int i = 0; i < drones; ++i) boot_ms.push_back(b.drone(i).tick_count());
  std::FILE* csv = nullptr;
  if (!args.csv.empty()) {
    csv = std::fopen(args.csv.c_str(), "w");
    if (!csv) {
      std::fprintf(stderr, "crazysim firmware diff: cannot write %s\n", args.csv.c_str());
      return 2;
    }
    std::string header = "t_s,drone";
    if (drones > 0)
      for (const auto& c : compared[0])
        if (c.missing.empty()) header += "," + c.name + ".builtin," + c.name + ".checkout";
    std::fprintf(csv, "%s\n", header.c_str());
  }
  // Times are whole ms: a bound given in decimal seconds counts as that ms.
  auto in_window = [&args](double t) {
    return t >= args.from_s - 1e-9 && t <= args.until_s + 1e-9;
  };
  std::int64_t samples = 0;
  std::string row;
  auto sample = [&] {
    const double t = dsl::time_to_seconds(a.now());
    for (int i = 0; i < drones; ++i) {
      if (csv) row = fmt::format("{:.3f},{}", t, builtin.drones[static_cast<std::size_t>(i)].name);
      for (auto& c : compared[static_cast<std::size_t>(i)]) {
        double va = 0, vb = 0;
        if (c.name == kTruthName) {
          va = (a.world().truth(i).position_m - b.world().truth(i).position_m).norm();
        } else if (c.missing.empty()) {
          va = a.drone(i).read_variable(c.a);
          vb = b.drone(i).read_variable(c.b);
        } else {
          continue;
        }
        if (in_window(t)) c.acc.add(t, va, vb);
        if (csv) row += fmt::format(",{},{}", va, vb);
      }
      if (csv) std::fprintf(csv, "%s\n", row.c_str());
    }
    if (in_window(t)) ++samples;
  };
  sample();
  for (bool more = true; more;) {  // the last step ticks too, then says false
    const dsl::SimTime before = a.now();
    more = a.step();
    b.step();
    if (a.now() != before) sample();
  }
  if (csv) std::fclose(csv);
  const rt::RunResult ra = a.result(), rb = b.result();

  bool within = true;
  std::vector<std::string> above;
  for (int i = 0; i < drones; ++i)
    for (const auto& c : compared[static_cast<std::size_t>(i)])
      if (c.missing.empty() && !c.acc.within()) {
        within = false;
        above.push_back(builtin.drones[static_cast<std::size_t>(i)].name + " " + c.name);
      }

  auto notable = [](const rt::RunResult& r) {
    std::vector<const rt::Event*> out;
    for (const auto& e : r.events)
      if (e.kind != "packet_lost") out.push_back(&e);
    return out;
  };

  if (args.json) {
    nlohmann::json j;
    j["scenario"] = args.file;
    j["checkout"] = dir;
    j["seed"] = builtin.seed;
    j["duration_s"] = dsl::time_to_seconds(builtin.duration);
    j["samples"] = samples;
    j["from_s"] = args.from_s;
    if (std::isfinite(args.until_s)) j["until_s"] = args.until_s;
    j["verdicts"] = {{"builtin", rt::verdict_name(ra.verdict)},
                     {"checkout", rt::verdict_name(rb.verdict)}};
    for (const auto* r : {&ra, &rb}) {
      nlohmann::json ev = nlohmann::json::array();
      for (const auto* e : notable(*r))
        ev.push_back(
            {{"time_s", e->time_s}, {"drone", e->drone}, {"kind", e->kind}, {"detail", e->detail}});
      j["events"][r == &ra ? "builtin" : "checkout"] = ev;
    }
    j["drones"] = nlohmann::json::array();
    for (int i = 0; i < drones; ++i) {
      nlohmann::json vars = nlohmann::json::array();
      for (const auto& c : compared[static_cast<std::size_t>(i)]) {
        nlohmann::json v{{"name", c.name}, {"unit", c.unit}};
        v["tolerance"] = c.tolerance ? nlohmann::json(*c.tolerance) : nlohmann::json(nullptr);
        if (!c.missing.empty()) {
          v["missing"] = c.missing;
          vars.push_back(v);
          continue;
        }
        const DiffStatistics s = c.acc.result();
        auto finite = [](double x) {
          return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json("inf");
        };
        v["max"] = finite(s.max);
        v["max_at_s"] = s.max_at_s;
        v["rms"] = finite(s.rms);
        v["samples_above"] = s.above;
        v["first_above_s"] = s.first_above_s ? nlohmann::json(*s.first_above_s) : nullptr;
        if (s.first_above_s && c.name != kTruthName) {
          v["builtin_at_first"] = s.a_at_first;
          v["checkout_at_first"] = s.b_at_first;
        }
        v["judged"] = c.tolerance.has_value();
        v["within"] = c.acc.within();
        vars.push_back(v);
      }
      j["drones"].push_back({{"name", builtin.drones[static_cast<std::size_t>(i)].name},
                             {"checkout_boot_ms", boot_ms[static_cast<std::size_t>(i)]},
                             {"variables", vars}});
    }
    j["within"] = within;
    std::fputs((j.dump(2) + "\n").c_str(), stdout);
    return within ? 0 : 1;
  }

  std::string out = fmt::format(
      "firmware diff {}: the built-in stack against {}\n"
      "seed {}, {:.3f} s, {} drone{}, {} samples per variable (1 kHz); verdicts: built-in {}, "
      "checkout {}\n",
      args.file, dir, builtin.seed, dsl::time_to_seconds(builtin.duration), drones,
      drones == 1 ? "" : "s", samples, rt::verdict_name(ra.verdict), rt::verdict_name(rb.verdict));
  if (args.from_s > 0 || std::isfinite(args.until_s))
    out += fmt::format(
        "judged from {:.3f} s{}\n", args.from_s,
        std::isfinite(args.until_s) ? fmt::format(" until {:.3f} s", args.until_s) : std::string());
  for (const auto* r : {&ra, &rb})
    for (const auto* e : notable(*r))
      out +=
          fmt::format("event on the {} run at {:.3f} s: {} {}: {}\n",
                      r == &ra ? "built-in" : "checkout", e->time_s, e->drone, e->kind, e->detail);
  for (int i = 0; i < drones; ++i) {
    out += fmt::format("{} (its checkout booted {} ms before t = 0)\n",
                       builtin.drones[static_cast<std::size_t>(i)].name,
                       boot_ms[static_cast<std::size_t>(i)]);
    out += fmt::format("  {:<24} {:<5} {:>9} {:>10} {:>8} {:>10}  {}\n", "variable", "unit",
                       "tolerance", "max", "at s", "rms", "first above tolerance");
    for (const auto& c : compared[static_cast<std::size_t>(i)]) {
      const std::string tol = c.tolerance ? num(*c.tolerance) : "-";
      if (!c.missing.empty()) {
        out += fmt::format(
            "  {:<24} {:<5} {:>9} {}\n", c.name, c.unit, tol,
            c.missing == "both" ? "in neither firmware" : "not in the " + c.missing + " firmware");
        continue;
      }
      const DiffStatistics s = c.acc.result();
      std::string first = c.tolerance ? "-" : "(not judged: --tolerance " + c.name + "=VALUE)";
      if (s.first_above_s) {
        first = fmt::format("{:.3f} s", *s.first_above_s);
        if (c.name != kTruthName)
          first += fmt::format(" (built-in {}, checkout {})", num(s.a_at_first), num(s.b_at_first));
        first += fmt::format(", {} samples above", s.above);
      }
      out += fmt::format("  {:<24} {:<5} {:>9} {:>10} {:>8.3f} {:>10}  {}\n", c.name, c.unit, tol,
                         num(s.max), s.max_at_s, num(s.rms), first);
    }
  }
  if (within) {
    out += "every variable within its tolerance\n";
  } else {
    std::string list;
    for (const auto& n : above) list += (list.empty() ? "" : ", ") + n;
    out += fmt::format("{} above tolerance: {}\n", above.size(), list);
  }
  std::fputs(out.c_str(), stdout);
  return within ? 0 : 1;
}

}  // namespace

void add_firmware_diff_command(CLI::App& firmware, Runner& run) {
  auto args = std::make_shared<DiffArgs>();
  auto* diff = firmware.add_subcommand(
      "diff",
      "Fly a scenario on the built-in stack and again with every drone on a checkout; print "
      "per log variable the max and rms difference and the first time above its tolerance");
  diff->add_option("FILE", args->file, "The scenario (.scn)")->required();
  diff->add_option("--against", args->against,
                   "The crazyflie-firmware checkout every drone flies in the second run")
      ->required();
  diff->add_option("--config", args->config,
                   "The checkout's configuration for every drone: a file of its configs/ or a "
                   "path (default cf2_defconfig, or the drone's own `config` line)");
  diff->add_option("--set", args->set,
                   "CONFIG_NAME=VALUE applied after the configuration, for every drone "
                   "(repeatable), as a block's `set` line")
      ->delimiter(',');
  diff->add_option("--log", args->logs, "More log variables to compare (a,b or repeated)")
      ->delimiter(',');
  diff->add_option("--tolerance", args->tolerances,
                   "NAME=VALUE: a variable's tolerance in its unit (repeatable; "
                   "truth.position for the true positions' distance)")
      ->delimiter(',');
  diff->add_flag("--json", args->json, "Print the report as one JSON object");
  diff->add_option("--from", args->from_s,
                   "Judge only samples from this time on, s (the CSV has them all)");
  diff->add_option("--until", args->until_s, "Judge only samples up to this time, s");
  diff->add_option("--csv", args->csv,
                   "Write every sample of both runs: t_s,drone,NAME.builtin,NAME.checkout,...");
  diff->callback([&run, args] { run = [args] { return run_diff(*args); }; });
}

}  // namespace crazysim::cli
