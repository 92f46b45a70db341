// crazysim: the command line. Exit codes: 0 all hold, 1 an expectation fails,
// 2 the input has errors, 3 internal error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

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
  try {
    app.parse(argc, argv);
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
