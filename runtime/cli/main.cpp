// crazysim: the command line. Exit codes: 0 all hold, 1 an expectation fails,
// 2 the input has errors, 3 internal error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "dsl/names.h"
#include "runtime/cli/commands.h"

int main(int argc, char** argv) {
  using namespace crazysim::cli;
  CLI::App app{"crazysim: lock-stepped, deterministic simulator for Crazyflie fleets"};
  app.set_version_flag("--version", std::string("crazysim ") + CRAZYSIM_VERSION);
  app.require_subcommand(1);
  Runner run;
  add_check_command(app, run);
  add_run_command(app, run);
  add_firmware_command(app, run);
  add_bench_command(app, run);
  add_serve_command(app, run);
  add_merge_command(app, run);
  add_app_command(app, run);
  add_fmt_command(app, run);
  add_lsp_command(app, run);
  add_help_formats_commands(app, run);
  // `crazysim chek FILE`: CLI11 would say only "A subcommand is required".
  if (argc >= 2 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::string(argv[1]) == "help") {  // as git and cargo answer it
      app.name(argv[0]);
      std::fputs(app.help().c_str(), stdout);
      return 0;
    }
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::string near = crazysim::dsl::closest_name(argv[1], names);
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      std::fprintf(
          stderr, "crazysim: unknown subcommand '%s'%s\nsubcommands: %s (crazysim --help)\n",
          argv[1], near.empty() ? "" : (" (the closest is '" + near + "')").c_str(), list.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RequiredError& e) {
    // `crazysim firmware` alone: CLI11 says only "A subcommand is required".
    for (const CLI::App* sub : app.get_subcommands()) {
      std::string list;
      for (const CLI::App* inner : sub->get_subcommands({}))
        list += (list.empty() ? "" : ", ") + inner->get_name();
      if (!list.empty() && sub->get_subcommands().empty()) {
        std::fprintf(stderr, "crazysim %s: which one? %s (crazysim %s --help)\n",
                     sub->get_name().c_str(), list.c_str(), sub->get_name().c_str());
        return 2;
      }
    }
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return run ? run() : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crazysim: internal error: %s\n", e.what());
    return 3;
  }
}
