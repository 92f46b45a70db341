// `crazysim firmware build DIR`: compiles a crazyflie-firmware checkout's portable sources
// (src/modules, src/utils, src/hal, src/deck/core, src/platform, src/config) with the
// system C compiler against the simulation platform layer (firmware/sdk/platform and the
// SDK's FreeRTOS headers), with the checkout's own Kconfig resolved into autoconf.h, into
// a per-checkout cache folder: one object per file, a static library, and (for a whole
// build) the objects linked with the platform layer's sources (firmware/sdk/platform/src)
// into a loadable module, firmware.so, with -Wl,--no-undefined. Not run yet
// (docs/firmware-in-the-loop.md, "Status").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace crazysim::rt::fwbuild {

struct FirmwareBuildOptions {
  std::string cache_dir;                 // "" = default_firmware_cache_dir()
  std::string sdk_dir;                   // "" = the SDK apps use (runtime/apps find_sdk_dir)
  std::string config = "cf2_defconfig";  // a file of configs/, or a path
  std::vector<std::string> set;          // CONFIG_X=value lines applied after the defconfig
  std::vector<std::string> only;         // if not empty: compile only these sources
                                         // (relative to the checkout); the rest is "not asked"
  // An app built into the firmware as the real build's out-of-tree apps are (its
  // app-config merged after the defconfig and before `set`, its Kbuild's sources compiled
  // with the checkout's flags and linked in; the firmware's own app_handler.c starts
  // appMain); "" = none. Absolute, or relative to the working directory.
  std::string app_dir;
  bool try_pending = false;  // also compile the files the platform layer cannot
                             // compile yet (their failures do not fail the build)
  int jobs = 0;              // 0 = the machine's processors
};

struct FileOutcome {
  enum Kind { Compiled, Failed, Skipped } kind;
  std::string source;  // relative to the checkout
  std::string reason;  // why skipped, or the first error of a failure
};

struct FirmwareBuildResult {
  bool ok = false;      // every file asked for compiled
  bool cached = false;  // the cache was fresh: nothing was compiled
  std::string checkout;
  std::string dir;       // the cache folder of this checkout, config and platform
  std::string library;   // dir/libcrazyflie.a
  std::string module;    // dir/firmware.so: linked (not with --only); "" otherwise
  std::string autoconf;  // dir/include/generated/autoconf.h
  std::vector<FileOutcome> files;
  std::vector<std::string> errors;  // located compiler errors ("src/x.c:1:2: error: ...")
  std::string log;                  // the compiler's whole output
  int compiled = 0, failed = 0, skipped = 0;
  int platform_sources = 0;  // platform layer files compiled into the module (+ version.c)
  double seconds = 0;
};

FirmwareBuildResult build_firmware(const std::string& checkout,
                                   const FirmwareBuildOptions& options = {});

// $CRAZYSIM_CACHE_DIR/firmware, else $XDG_CACHE_HOME/crazysim/firmware, else
// ~/.cache/crazysim/firmware.
std::string default_firmware_cache_dir();

// The files of the portable folders that are left out on purpose, and why (they drive
// hardware that crazysim simulates beneath the drivers), and the ones the platform layer
// cannot compile yet. Exposed for the docs and tests.
struct SourcePolicy {
  const char* source;
  const char* reason;
};
const std::vector<SourcePolicy>& hardware_sources();
const std::vector<SourcePolicy>& pending_sources();

// Exposed for tests. The generated version.c for a checkout (what the real build's
// versionTemplate.py would produce), and the linker's undefined references as
// "link: undefined symbol X (used by src/x.c)" lines, the objects named relative to
// work/obj/.
std::string version_source(const std::filesystem::path& checkout);
std::vector<std::string> undefined_symbols(const std::string& log,
                                           const std::filesystem::path& work);

}  // namespace crazysim::rt::fwbuild
