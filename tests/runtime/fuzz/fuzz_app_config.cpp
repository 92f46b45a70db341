// libFuzzer target over an app folder's build description (runtime/apps/app_config.h):
// its app-config text and its Kbuild files. The input is split at bytes 0x01 into the
// app-config, the folder's Kbuild and src/Kbuild; they are written into a scratch app
// folder (with a few sources for the Kbuild lines to name) and read as `crazysim app build`
// reads them. Any bytes in, sources and errors out, never a crash, a hang or a sanitizer
// report; every source found is a file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/apps/app_config.h"

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_app_config: %s: %s\n", what, detail.c_str());
  std::abort();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("crazysim_fuzz_app_" + std::to_string(getpid()));
    fs::create_directories(d / "src" / "sub");
    for (const char* f : {"src/app.c", "src/controller.cpp", "src/sub/helper.c", "main.c"}) {
      write(d / f, "int x;\n");
    }
    write(d / "src" / "sub" / "Kbuild", "obj-y += helper.o\n");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> parts(3);
  std::size_t k = 0;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0x01 && k + 1 < parts.size()) {
      ++k;
      continue;
    }
    parts[k].push_back(static_cast<char>(data[i]));
  }
  const fs::path& dir = scratch();
  std::vector<std::string> errors;
  const crazysim::rt::apps::AppConfig config =
      crazysim::rt::apps::parse_app_config(parts[0], &errors);
  (void)crazysim::rt::apps::autoconf_header(config);
  write(dir / "Kbuild", parts[1]);
  write(dir / "src" / "Kbuild", parts[2]);
  errors.clear();
  const auto sources = crazysim::rt::apps::find_app_sources(dir.string(), config, &errors);
  for (const auto& f : sources.files) {
    if (!fs::is_regular_file(f)) fail("a source that is no file", f);
  }
  for (const auto& e : errors) {
    if (e.empty()) fail("an empty error", "");
  }
  return 0;
}
