// `crazysim check FILE...`: flies each scenario and prints, per expectation, its
// line, verdict and margin, then the scenario's verdict. Exit: 2 errors, 1 a failure, 0.
#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "dsl/frontend.h"
#include "runtime/cli/commands.h"
#include "runtime/sim/simulation.h"

namespace crazysim::cli {
namespace {

struct CheckArgs {
  std::vector<std::string> files;
  int threads = 0;
  double timeout_s = 0;
  bool syntax_only = false;
};

std::string format_margin(const rt::ExpectationResult& e) {
  if (!e.margin) return "";
  std::string s = fmt::format("margin {:+.3f} {}", *e.margin, e.unit);
  if (e.worst_time_s) {
    s += fmt::format(" (worst at {:.3f} s", *e.worst_time_s);
    for (const auto& d : e.worst_drones) s += ", " + d;
    s += ")";
  }
  return s;
}

int check(const CheckArgs& args) {
  int exit_code = 0;
  const int threads =
      args.threads > 0 ? args.threads : std::max(1u, std::thread::hardware_concurrency());
  for (const auto& file : args.files) {
    dsl::LoadResult loaded = dsl::load_scenario_file(file);
    for (const auto& d : loaded.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
    if (!loaded.ok()) {
      std::printf("%s: ERROR (the scenario has errors)\n", file.c_str());
      exit_code = std::max(exit_code, 2);
      continue;
    }
    if (args.syntax_only) {  // checked, not flown
      std::printf("%s: OK (syntax; %zu variant%s)\n", file.c_str(), loaded.variants.size(),
                  loaded.variants.size() == 1 ? "" : "s");
      continue;
    }
    for (const auto& scenario : loaded.variants) {
      rt::RunOptions opts;
      opts.threads = threads;
      opts.timeout_s = args.timeout_s;
      rt::RunResult r = rt::run_scenario(scenario, opts);
      const std::string label =
          scenario.variant.empty() ? file : file + " [" + scenario.variant + "]";
      for (const auto& d : r.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
      for (const auto& e : r.expectations) {
        std::printf("%s:%d: %-5s %s  %s\n", file.c_str(), e.line, rt::verdict_name(e.verdict),
                    e.text.c_str(), format_margin(e).c_str());
      }
      for (const auto& ev : r.events)
        std::printf("%s: event at %.3f s: %s %s %s\n", file.c_str(), ev.time_s, ev.drone.c_str(),
                    ev.kind.c_str(), ev.detail.c_str());
      std::string verdict = rt::verdict_name(r.verdict);
      std::transform(verdict.begin(), verdict.end(), verdict.begin(), ::toupper);
      std::printf("%s: %s (%zu expectations, %.1f s simulated in %.2f s, %.1fx real time)\n",
                  label.c_str(), verdict.c_str(), r.expectations.size(), r.sim_time_s,
                  r.timing.wall_s, r.timing.rtf);
      if (r.verdict == rt::Verdict::Error) exit_code = std::max(exit_code, 2);
      if (r.verdict == rt::Verdict::Fail) exit_code = std::max(exit_code, 1);
    }
  }
  return exit_code;
}

}  // namespace

void add_check_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand("check", "Fly scenarios and judge their expectations");
  cmd->add_option("files", args->files, "Scenario files")->required();
  cmd->add_option("-j,--jobs", args->threads, "Worker threads in all (default: cores)");
  cmd->add_option("--timeout", args->timeout_s, "Wall-time limit per run, s");
  cmd->add_flag("--syntax", args->syntax_only,
                "Only check the files (language and units), do not fly");
  cmd->callback([&run, args] { run = [args] { return check(*args); }; });
}

}  // namespace crazysim::cli
