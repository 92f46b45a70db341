// `crazysim app build DIR`: builds an app folder (runtime/apps/app_build.h) and prints
// where its shared object is; a compile error prints the compiler's messages and exits 2.
//   crazysim app build examples/apps/hello_world
//   crazysim app sdk                      (prints the SDK folder apps compile against)
#include <cstdio>
#include <string>

#include "runtime/apps/app_build.h"
#include "runtime/cli/commands.h"

namespace crazysim::cli {

void add_app_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("app", "Build Crazyflie apps (C/C++ firmware code)");
  cmd->require_subcommand(1);
  auto* build = cmd->add_subcommand("build", "Compile an app folder (src/, app-config, Kbuild)");
  static std::string dir;
  static bool verbose = false;
  build->add_option("DIR", dir, "The app's folder")->required();
  build->add_flag("-v,--verbose", verbose, "Print the compiler commands");
  build->callback([&run] {
    run = [] {
      rt::apps::BuildOptions o;
      o.verbose = verbose;
      const rt::apps::BuildResult r = rt::apps::build_app(dir, o);
      if (!r.ok) {
        if (!r.log.empty()) std::fputs(r.log.c_str(), stderr);
        if (r.log.empty() || verbose) {
          for (const auto& e : r.errors) std::fprintf(stderr, "%s\n", e.c_str());
        }
        std::fprintf(stderr, "crazysim: the app in %s does not build\n", dir.c_str());
        return 2;
      }
      std::printf("%s%s\n", r.shared_object.c_str(), r.cached ? " (cached)" : "");
      return 0;
    };
  });
  auto* sdk = cmd->add_subcommand("sdk", "Print the folder of the SDK headers");
  sdk->callback([&run] {
    run = [] {
      const std::string s = rt::apps::find_sdk_dir();
      if (s.empty()) {
        std::fprintf(stderr, "crazysim: the SDK was not found (set CRAZYSIM_SDK_DIR)\n");
        return 3;
      }
      std::printf("%s/include\n", s.c_str());
      return 0;
    };
  });
}

}  // namespace crazysim::cli
