// An app folder as the real firmware's examples lay it out: `app-config` (Kconfig lines,
// CONFIG_NAME=value) and Kbuild files (`obj-y += file.o` and `obj-y += subdir/`) under
// the folder and src/. Without a Kbuild, every .c/.cpp under src/ is built.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace crazysim::rt::apps {

struct AppConfig {
  // CONFIG_ values as written ("y", "n", "350", "\"text\""), by name without the prefix
  // kept: "CONFIG_CONTROLLER_OOT" -> "y".
  std::map<std::string, std::string> values;
  bool enabled(const std::string& name) const {
    auto it = values.find(name);
    return it != values.end() && it->second == "y";
  }
};

// Parses app-config text; malformed lines go to `errors` as "LINE: message".
AppConfig parse_app_config(const std::string& text, std::vector<std::string>* errors);

// The sources of the app in folder `dir` (absolute paths, sorted as the Kbuild files list
// them), and the extra compiler flags of `ccflags-y` lines. Errors (a listed file that does
// not exist, no sources at all) go to `errors`.
struct AppSources {
  std::vector<std::string> files;
  std::vector<std::string> cflags;
};
AppSources find_app_sources(const std::string& dir, const AppConfig& config,
                            std::vector<std::string>* errors);

// The text of autoconf.h for `config` (as Kconfig generates it: y -> 1, n -> absent,
// numbers and strings as written).
std::string autoconf_header(const AppConfig& config);

}  // namespace crazysim::rt::apps
