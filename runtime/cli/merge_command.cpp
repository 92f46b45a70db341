// `crazysim merge`: placeholder until its issue lands; it says so and exits 3.
#include <cstdio>

#include "runtime/cli/commands.h"

namespace crazysim::cli {

void add_merge_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("merge", "(not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&run] {
    run = [] {
      std::fprintf(stderr, "crazysim merge: not implemented yet\n");
      return 3;
    };
  });
}

}  // namespace crazysim::cli
