// The object lists of a crazyflie-firmware checkout's Kbuild files, as its Kbuild build
// reads them: `obj-y += a.o dir/`, `obj-$(CONFIG_X) += ...` (on when CONFIG_X is y),
// `name-objs := ...` (an object made of others), `ifeq`/`ifneq (A,B)` ... `else` ...
// `endif` on $(CONFIG_X) values. Make rules and recipes are ignored.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace crazysim::rt::fwbuild {

struct KbuildObject {
  std::string source;  // relative to the checkout: "src/modules/src/stabilizer.c", or the
                       // object's name ("src/utils/src/version.o") when no source exists
  bool has_source = false;
  bool enabled = false;   // in the build with this configuration
  std::string condition;  // what switched it off: "CONFIG_X is not set", "in dir/ (...)"
  std::string listed_at;  // "src/modules/src/Kbuild:12"
  std::string made_of;    // for a composite object: its parts as listed ("version_gen.o")
};

// Walks `dir`'s Kbuild (relative to `root`) and every subfolder it names. `config` maps
// "CONFIG_X" to its value as auto.conf writes it (y, numbers, "quoted strings").
std::vector<KbuildObject> read_kbuild_tree(const std::string& root, const std::string& dir,
                                           const std::map<std::string, std::string>& config,
                                           std::vector<std::string>* errors);

}  // namespace crazysim::rt::fwbuild
