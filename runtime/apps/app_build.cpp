#include "runtime/apps/app_build.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "runtime/apps/build_tools.h"

namespace crazysim::rt::apps {

namespace fs = std::filesystem;

namespace {

bool is_cxx(const std::string& f) {
  const auto e = fs::path(f).extension().string();
  return e == ".cpp" || e == ".cc" || e == ".cxx";
}

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// Every file of the folder that can change the build, sorted.
std::vector<fs::path> hashed_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    if (name == "Kbuild" || name == "app-config" || ext == ".c" || ext == ".cpp" || ext == ".cc" ||
        ext == ".cxx" || ext == ".h" || ext == ".hpp") {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string default_cache_dir() {
  if (const char* c = std::getenv("CRAZYSIM_CACHE_DIR"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) {
    return (fs::path(x) / "crazysim" / "apps").string();
  }
  if (const char* h = std::getenv("HOME"); h && *h) {
    return (fs::path(h) / ".cache" / "crazysim" / "apps").string();
  }
  return "/tmp/crazysim-cache-" + std::to_string(getuid()) + "/apps";
}

std::string find_sdk_dir() {
  auto usable = [](const fs::path& p) {
    std::error_code ec;
    return fs::exists(p / "include" / "stabilizer_types.h", ec) &&
           fs::exists(p / "src" / "crazysim_app_glue.c", ec);
  };
  if (const char* e = std::getenv("CRAZYSIM_SDK_DIR"); e && *e && usable(e)) return e;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "crazysim" / "sdk";
    if (usable(installed)) return installed.lexically_normal().string();
  }
#ifdef CRAZYSIM_SOURCE_SDK_DIR
  if (usable(CRAZYSIM_SOURCE_SDK_DIR)) return CRAZYSIM_SOURCE_SDK_DIR;
#endif
  return "";
}

BuildResult build_app(const std::string& dir_text, const BuildOptions& options) {
  BuildResult r;
  std::error_code ec;
  const fs::path dir = fs::absolute(dir_text, ec).lexically_normal();
  r.app_dir = dir.string();
  if (!fs::is_directory(dir, ec)) {
    r.errors.push_back(dir_text + ": no such app folder");
    return r;
  }
  const std::string sdk = options.sdk_dir.empty() ? find_sdk_dir() : options.sdk_dir;
  if (sdk.empty()) {
    r.errors.push_back("the crazysim SDK headers were not found (set CRAZYSIM_SDK_DIR)");
    return r;
  }
  std::vector<std::string> errors;
  const fs::path config_path = dir / "app-config";
  r.config = parse_app_config(fs::exists(config_path) ? read_file(config_path) : "", &errors);
  for (auto& e : errors) e = "app-config:" + e;
  const AppSources sources = find_app_sources(dir.string(), r.config, &errors);
  if (!errors.empty()) {
    r.errors = errors;
    return r;
  }
  const bool any_cxx = std::any_of(sources.files.begin(), sources.files.end(), is_cxx);
  const std::string cc = env_or("CC", "cc"), cxx = env_or("CXX", "c++");
  std::string flags = "-O2 -g -fPIC -fno-semantic-interposition -Wall -D__CRAZYSIM__=1";
  for (const auto& f : sources.cflags) flags += " " + shell_quote(f);

  Fnv h;
  h.add("crazysim-app-build-1");
  h.add(cc);
  h.add(cxx);
  h.add(flags);
  for (const auto& f : hashed_files(dir)) {
    h.add(fs::relative(f, dir).string());
    h.add(read_file(f));
  }
  for (const auto& f : hashed_files(sdk)) {
    h.add(fs::relative(f, sdk).string());
    h.add(read_file(f));
  }
  r.hash = h.hex();

  const fs::path cache = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
  const fs::path final_dir = cache / r.hash;
  r.shared_object = (final_dir / "app.so").string();
  if (fs::exists(r.shared_object, ec)) {
    r.ok = true;
    r.cached = true;
    return r;
  }
  static std::atomic<int> counter{0};
  const fs::path work = cache / (r.hash + ".tmp-" + std::to_string(getpid()) + "-" +
                                 std::to_string(counter.fetch_add(1)));
  fs::create_directories(work / "include", ec);
  if (ec) {
    r.errors.push_back("cannot create the build folder " + work.string() + ": " + ec.message());
    return r;
  }
  std::ofstream(work / "include" / "autoconf.h") << autoconf_header(r.config);

  const std::string includes = "-I" + shell_quote((work / "include").string()) + " -I" +
                               shell_quote((fs::path(sdk) / "include").string());
  std::vector<std::string> objects;
  int index = 0;
  bool failed = false;
  auto compile = [&](const std::string& src, bool cxx_file) {
    const std::string obj = (work / ("o" + std::to_string(index++) + ".o")).string();
    const std::string rel = fs::relative(src, dir).string();
    const std::string cmd = "cd " + shell_quote(dir.string()) + " && " + (cxx_file ? cxx : cc) +
                            " " + (cxx_file ? "-std=gnu++17" : "-std=gnu11") + " " + flags + " " +
                            includes + " -c " + shell_quote(rel) + " -o " + shell_quote(obj);
    if (options.verbose) std::fprintf(stderr, "%s\n", cmd.c_str());
    std::string out;
    if (run_command(cmd, &out) != 0) failed = true;
    r.log += out;
    objects.push_back(obj);
  };
  for (const auto& f : sources.files) compile(f, is_cxx(f));
  if (!failed) compile((fs::path(sdk) / "src" / "crazysim_app_glue.c").string(), false);
  if (!failed) {
    std::string cmd = std::string(any_cxx ? cxx : cc) + " -shared -Wl,-Bsymbolic -o " +
                      shell_quote((work / "app.so").string());
    for (const auto& o : objects) cmd += " " + shell_quote(o);
    cmd += " -lm";
    if (options.verbose) std::fprintf(stderr, "%s\n", cmd.c_str());
    std::string out;
    if (run_command(cmd, &out) != 0) failed = true;
    r.log += out;
  }
  std::ofstream(work / "build.log") << r.log;
  if (failed) {
    r.errors = compiler_errors(r.log);
    if (r.errors.empty()) {
      std::string first = r.log.substr(0, r.log.find('\n'));
      r.errors.push_back(first.empty() ? "the compiler failed without output" : first);
    }
    fs::remove_all(work, ec);
    return r;
  }
  for (const auto& o : objects) fs::remove(o, ec);
  fs::rename(work, final_dir, ec);
  if (ec) fs::remove_all(work, ec);  // another build of the same hash won the race
  r.ok = fs::exists(r.shared_object);
  if (!r.ok) r.errors.push_back("the build's output is missing from " + final_dir.string());
  return r;
}

}  // namespace crazysim::rt::apps
