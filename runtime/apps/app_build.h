// `crazysim app build DIR`: compiles an app folder with the system's C compiler (cc, or c++
// for C++ sources; $CC and $CXX override) into a shared object, position-independent,
// against the SDK headers, cached by a hash of every source, header, config and flag.
#pragma once

#include <string>
#include <vector>

#include "runtime/apps/app_config.h"

namespace crazysim::rt::apps {

struct BuildOptions {
  std::string cache_dir;  // "" = default_cache_dir()
  std::string sdk_dir;    // "" = find_sdk_dir()
  bool verbose = false;   // print the commands (crazysim app build -v)
};

struct BuildResult {
  bool ok = false;
  bool cached = false;        // found in the cache, not compiled
  std::string app_dir;        // absolute
  std::string shared_object;  // the built app (in the cache)
  std::string hash;           // of sources + flags, 16 hex digits
  AppConfig config;
  // What stopped the build: each compiler error as "src/file.c:LINE:COL: error: text"
  // (paths relative to the app folder), or the reason when there is no compiler output.
  std::vector<std::string> errors;
  std::string log;  // the compiler's whole output
};

BuildResult build_app(const std::string& dir, const BuildOptions& options = {});

// $CRAZYSIM_CACHE_DIR, else $XDG_CACHE_HOME/crazysim/apps, else ~/.cache/crazysim/apps.
std::string default_cache_dir();

// The SDK (include/ and src/): $CRAZYSIM_SDK_DIR, else share/crazysim/sdk beside the
// installed executable, else the source tree's firmware/sdk. "" when none exists.
std::string find_sdk_dir();

}  // namespace crazysim::rt::apps
