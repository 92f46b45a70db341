// `crazysim serve FILE`: fly a scenario in real time for external clients (cflib, cfclient,
// Crazyswarm2, the C++ client) over UDP; see runtime/serve/serve_session.h.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "runtime/cli/commands.h"
#include "runtime/cli/report_paths.h"
#include "runtime/cli/validators.h"
#include "runtime/serve/realtime_pacer.h"
#include "runtime/serve/serve_session.h"

namespace crazysim::cli {

void add_serve_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "serve", "Fly a scenario in real time; drones answer cflib on udp://127.0.0.1:19850 + k");
  const CLI::Validator positive = positive_number();
  auto options = std::make_shared<rt::ServeOptions>();
  cmd->add_option("FILE", options->file, "Scenario file")->required();
  cmd->add_option("--speed", options->speed,
                  "Simulated seconds per wall second, from 0.001 to 10000 (default 1)")
      ->check(number_between(rt::kMinSpeed, rt::kMaxSpeed));
  cmd->add_flag("--timeline", options->timeline,
                "Also play the scenario's timeline (default: only external clients fly)");
  cmd->add_option("--base-port", options->base_port,
                  "UDP port of the first drone; drone k listens on base + k (default 19850; "
                  "0: free ports the kernel picks, printed with the ready line)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--bind", options->bind, "Address to bind (default 127.0.0.1)");
  // -j means the same in every subcommand that flies: worker threads in all (docs/clients.md).
  cmd->add_option("-j,--jobs", options->threads,
                  "Worker threads in all, for the fleet's partitions (default 1)")
      ->check(positive);
  cmd->add_option("--threads", options->threads, "The old name of -j, --jobs")
      ->check(positive)
      ->group("");  // hidden: kept so that scripts written for it still run
  cmd->add_option("--json", options->json_path,
                  "Write the session's verdicts as JSON (check --json's report, one run)");
  cmd->add_option("--junit", options->junit_path,
                  "Write the session's verdicts as JUnit XML (check --junit's report)");
  cmd->callback([&run, options] {
    run = [options] {
      // Before serving: a report that cannot be written fails now, not after the session.
      // The standard output carries the URIs and the ready line a client script reads.
      std::vector<std::string> problems =
          report_path_problems({{"--json", options->json_path}, {"--junit", options->junit_path}});
      for (const std::string* p : {&options->json_path, &options->junit_path})
        if (to_stdout(*p))
          problems.push_back((p == &options->json_path ? "--json" : "--junit") +
                             std::string(" -: serve's standard output carries its ready line; "
                                         "write the report to a file"));
      for (const auto& p : problems) std::fprintf(stderr, "crazysim serve: %s\n", p.c_str());
      if (!problems.empty()) return 2;
      return rt::serve(*options);
    };
  });
}

}  // namespace crazysim::cli
