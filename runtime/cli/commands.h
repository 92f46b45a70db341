// The crazysim subcommands. Each lives in its own file and adds itself to the CLI.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace crazysim::cli {

// A registered subcommand returns its exit code through the callback it sets.
using ExitCode = int;
using Runner = std::function<ExitCode()>;

void add_check_command(CLI::App& app, Runner& run);     // check_command.cpp
void add_run_command(CLI::App& app, Runner& run);       // run_command.cpp
void add_firmware_command(CLI::App& app, Runner& run);  // firmware_command.cpp
// `crazysim firmware diff`, under the `firmware` subcommand (firmware_diff.cpp).
void add_firmware_diff_command(CLI::App& firmware, Runner& run);
void add_bench_command(CLI::App& app, Runner& run);  // bench_command.cpp
void add_serve_command(CLI::App& app, Runner& run);  // serve_command.cpp
void add_merge_command(CLI::App& app, Runner& run);  // merge_command.cpp
void add_app_command(CLI::App& app, Runner& run);    // app_command.cpp
void add_fmt_command(CLI::App& app, Runner& run);    // fmt_command.cpp
void add_lsp_command(CLI::App& app, Runner& run);    // lsp_command.cpp
// `crazysim completion bash|zsh` and the hidden `crazysim manpage`, generated from `app`
// as it is when they run (help_formats.cpp): add them last.
void add_help_formats_commands(CLI::App& app, Runner& run);

}  // namespace crazysim::cli
