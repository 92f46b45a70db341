// libFuzzer target over the Kconfig evaluator that configures a firmware checkout
// (runtime/fwbuild/kconfig.h): the input, split at the first byte 0x01, is a Kconfig file
// and a defconfig. The Kconfig is written into a scratch folder and read from there, so
// that its `source` lines read files (itself included). Any bytes in, a resolved
// configuration and located errors out, never a crash, a hang or a sanitizer report;
// resolving twice gives the same configuration.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/fwbuild/kconfig.h"

namespace fs = std::filesystem;

namespace {

const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("crazysim_fuzz_kconfig_" + std::to_string(getpid()));
    fs::create_directories(d / "src");
    std::ofstream(d / "src" / "Kconfig") << "config SUB\n\tbool \"sub\"\n\tdefault y\n";
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto nul = text.find('\x01');
  const std::string kconfig = text.substr(0, nul);
  const std::string defconfig = nul == std::string::npos ? "" : text.substr(nul + 1);
  {
    std::ofstream out(scratch() / "Kconfig", std::ios::binary | std::ios::trunc);
    out << kconfig;
  }
  crazysim::rt::fwbuild::Kconfig k;
  k.parse_file(scratch().string(), "Kconfig");
  k.read_config_text(defconfig, "defconfig");
  const auto first = k.resolved();
  const std::string header = k.autoconf_header();
  (void)k.config_map();
  if (k.resolved() != first || k.autoconf_header() != header) {
    std::fprintf(stderr, "fuzz_kconfig: resolving twice differs\n");
    std::abort();
  }
  for (const auto& e : k.errors()) {
    if (e.empty()) {
      std::fprintf(stderr, "fuzz_kconfig: an empty error\n");
      std::abort();
    }
  }
  return 0;
}
