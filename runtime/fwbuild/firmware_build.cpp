#include "runtime/fwbuild/firmware_build.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "runtime/apps/app_build.h"
#include "runtime/apps/app_config.h"
#include "runtime/apps/build_tools.h"
#include "runtime/fwbuild/kbuild.h"
#include "runtime/fwbuild/kconfig.h"

namespace crazysim::rt::fwbuild {

namespace fs = std::filesystem;

namespace {

// The portable folders: their Kbuild-listed files are compiled unless a table below says
// why not. Everything else the Kbuild lists drives hardware or is vendor code.
const char* const kPortable[] = {"src/modules/",   "src/utils/",    "src/hal/",
                                 "src/deck/core/", "src/platform/", "src/config/"};

// Sources outside those folders that run as they are, above chips the platform layer
// simulates (firmware/sdk/platform/src/fw_decks.c): deck discovery over one-wire (the
// simulated nRF51 answers with the scenario's decks) and the Flow deck v2's drivers (the
// PMW3901 and VL53L1x beneath them).
const char* const kSimulatedDeckSources[] = {"src/deck/backends/deck_backend_onewire.c",
                                             "src/deck/drivers/src/flowdeck_v1v2.c",
                                             "src/deck/drivers/src/zranger2.c"};

struct FolderReason {
  const char* prefix;
  const char* reason;
};
const FolderReason kOtherFolders[] = {
    {"src/drivers/", "driver: talks to a chip or bus that crazysim simulates beneath it"},
    {"src/deck/drivers/", "deck driver: crazysim has no model of this deck's hardware yet"},
    {"src/deck/api/", "deck pin and bus API (GPIO, ADC, SPI, UART): hardware"},
    {"src/deck/backends/", "deck discovery over the DeckCtrl bus or forced: hardware"},
    {"src/lib/", "vendor library (STM32 peripherals, USB, FatFS, VL53L1 driver)"},
    {"src/init/", "STM32 start-up code and main()"},
    {"app_api/", "the app API test (CONFIG_APP_API_TEST)"},
};

}  // namespace

const std::vector<SourcePolicy>& hardware_sources() {
  static const std::vector<SourcePolicy> k = {
#include "runtime/fwbuild/hardware_sources.inc"
  };
  return k;
}

const std::vector<SourcePolicy>& pending_sources() {
  static const std::vector<SourcePolicy> k = {
#include "runtime/fwbuild/pending_sources.inc"
  };
  return k;
}

namespace {

// The Makefile's `INCLUDES += -I...` folders (relative to the checkout) and its
// unconditional `ARCH_CFLAGS += -D...` defines, with $(srctree) and its simple variables
// expanded. Folders that do not exist (the absent submodules) are dropped.
void makefile_flags(const fs::path& root, std::vector<std::string>* includes,
                    std::vector<std::string>* defines) {
  std::map<std::string, std::string> vars{{"srctree", "."}};
  auto expand = [&vars](std::string s) {
    for (int round = 0; round < 8 && s.find("$(") != std::string::npos; ++round) {
      std::string out;
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '(') {
          const auto close = s.find(')', i);
          if (close == std::string::npos) break;
          auto it = vars.find(s.substr(i + 2, close - i - 2));
          out += it == vars.end() ? "" : it->second;
          i = close;
        } else {
          out += s[i];
        }
      }
      s = out;
    }
    return s;
  };
  std::istringstream in(apps::read_file(root / "Makefile"));
  std::string line;
  int depth = 0;
  static const std::regex kAssign(R"(^([A-Za-z_][A-Za-z0-9_]*)\s*(\+=|:=|\?=|=)\s*(.*)$)");
  while (std::getline(in, line)) {
    if (line.rfind("ifeq", 0) == 0 || line.rfind("ifneq", 0) == 0 || line.rfind("ifdef", 0) == 0 ||
        line.rfind("ifndef", 0) == 0) {
      ++depth;
      continue;
    }
    if (line.rfind("endif", 0) == 0) {
      depth = std::max(0, depth - 1);
      continue;
    }
    std::smatch m;
    if (depth > 0 || !std::regex_match(line, m, kAssign)) continue;
    const std::string name = m[1], how = m[2], value = m[3];
    if (name == "INCLUDES" || name == "ARCH_CFLAGS") {
      std::istringstream items(expand(value));
      std::string item;
      while (items >> item) {
        if (name == "INCLUDES" && item.rfind("-I", 0) == 0) {
          std::string dir = fs::path(item.substr(2)).lexically_normal().string();
          if (dir.find("KBUILD_OUTPUT") != std::string::npos) continue;
          if (fs::is_directory(root / dir)) includes->push_back(dir);
        } else if (name == "ARCH_CFLAGS" && item.rfind("-D", 0) == 0) {
          defines->push_back(item);
        }
      }
    } else if (how != "+=") {
      if (how == "?=" && vars.count(name)) continue;
      vars[name] = expand(value);
    }
  }
}

bool under(const std::string& path, const char* prefix) { return path.rfind(prefix, 0) == 0; }

const char* policy_reason(const std::vector<SourcePolicy>& table, const std::string& src) {
  for (const auto& p : table) {
    if (src == p.source) return p.reason;
  }
  return nullptr;
}

// Every file of the checkout that can change the build: path, size and modification
// time (the tree is large; its contents are not read).
void hash_tree(const fs::path& root, apps::Fnv& h) {
  std::vector<std::string> entries;
  std::error_code ec;
  for (const char* top : {"src", "app_api", "configs", "Kconfig", "Makefile"}) {
    const fs::path p = root / top;
    if (fs::is_regular_file(p, ec)) {
      entries.push_back(top);
      continue;
    }
    if (!fs::is_directory(p, ec)) continue;
    for (auto it = fs::recursive_directory_iterator(p, ec); it != fs::end(it); it.increment(ec)) {
      if (it->is_regular_file(ec)) entries.push_back(fs::relative(it->path(), root).string());
    }
  }
  std::sort(entries.begin(), entries.end());
  for (const auto& e : entries) {
    struct stat st {};
    if (::stat((root / e).c_str(), &st) != 0) continue;
    h.add(e + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
          std::to_string(st.st_mtim.tv_nsec));
  }
}

void hash_headers(const fs::path& dir, apps::Fnv& h) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    h.add(fs::relative(f, dir).string());
    h.add(apps::read_file(f));
  }
}

const char* kind_word(FileOutcome::Kind k) {
  return k == FileOutcome::Compiled ? "compiled" : k == FileOutcome::Failed ? "failed" : "skipped";
}

void write_manifest(const fs::path& p, const FirmwareBuildResult& r) {
  std::ofstream out(p);
  for (const auto& f : r.files)
    out << kind_word(f.kind) << '\t' << f.source << '\t' << f.reason << '\n';
}

bool read_manifest(const fs::path& p, FirmwareBuildResult& r) {
  std::ifstream in(p);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    const auto a = line.find('\t');
    const auto b = line.find('\t', a + 1);
    if (a == std::string::npos || b == std::string::npos) return false;
    const std::string k = line.substr(0, a);
    FileOutcome f{k == "compiled" ? FileOutcome::Compiled
                  : k == "failed" ? FileOutcome::Failed
                                  : FileOutcome::Skipped,
                  line.substr(a + 1, b - a - 1), line.substr(b + 1)};
    r.files.push_back(f);
  }
  return true;
}

void count(FirmwareBuildResult& r) {
  r.compiled = r.failed = r.skipped = 0;
  for (const auto& f : r.files) {
    (f.kind == FileOutcome::Compiled ? r.compiled
     : f.kind == FileOutcome::Failed ? r.failed
                                     : r.skipped)++;
  }
}

}  // namespace

// The version file the real build generates from src/utils/src/version.vtpl with
// tools/make/versionTemplate.py: the same symbols (V_SLOCAL_REVISION, V_SREVISION, V_STAG,
// V_BRANCH, V_MODIFIED, V_PRODUCTION_RELEASE, V_REVISION_0/1) and the same read-only
// `firmware` param group, written by crazysim. The values follow the script: a
// build_info.json beside the Makefile gives a production release of its tag; else the
// checkout's own git (only a .git of the checkout itself) gives the revision, tag and
// modified state; else (a release tarball, as the vendored one) every string is "NA",
// the numbers 0, not modified, not a production release.
std::string version_source(const fs::path& root) {
  std::string revision = "NA", local = "NA", tag = "NA", branch = "NA";
  std::string rev0 = "0x0", rev1 = "0x0", modified = "false", production = "false";
  std::error_code ec;
  const std::string info = apps::read_file(root / "build_info.json");
  std::smatch m;
  static const std::regex kTag(R"re("tag"\s*:\s*"([^"]*)")re");
  auto trim = [](std::string t) {
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
    return t;
  };
  if (std::regex_search(info, m, kTag)) {
    tag = m[1];
    production = "true";
  } else if (fs::exists(root / ".git", ec)) {
    const std::string git = "git -C " + apps::shell_quote(root.string()) + " ";
    std::string head;
    if (apps::run_command(git + "rev-parse HEAD", &head) == 0 && trim(head).size() >= 12) {
      head = trim(head);
      revision = head.substr(0, 12);
      rev0 = "0x" + head.substr(0, 8);
      rev1 = "0x" + head.substr(8, 4);
      std::string describe;
      local = "0";
      if (apps::run_command(git + "describe --abbrev=12 --tags HEAD", &describe) == 0) {
        // tag[-count-gHASH]: the count is the local revision.
        std::vector<std::string> parts;
        std::istringstream in(trim(describe));
        std::string part;
        while (std::getline(in, part, '-')) parts.push_back(part);
        if (parts.size() >= 3) {
          local = parts[parts.size() - 2];
          parts.resize(parts.size() - 2);
        }
        tag.clear();
        for (std::size_t i = 0; i < parts.size(); ++i) tag += (i ? "-" : "") + parts[i];
      }
      if (local != "0") tag += " +" + local;
      std::string b;
      if (apps::run_command(git + "rev-parse --abbrev-ref HEAD", &b) == 0) branch = trim(b);
      std::string status;
      if (apps::run_command(git + "status --porcelain -uno", &status) == 0 &&
          !trim(status).empty()) {
        modified = "true";
      }
    }
  }
  auto c_string = [](const std::string& v) {
    std::string q = "\"";
    for (char c : v) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return q + "\"";
  };
  return "/* Generated by crazysim firmware build: the version the real build's\n"
         " * versionTemplate.py would give this checkout. */\n"
         "#include <stdbool.h>\n#include <stdint.h>\n\n#include \"param.h\"\n\n"
         "const char *V_SLOCAL_REVISION = " +
         c_string(local) +
         ";\n"
         "const char *V_SREVISION = " +
         c_string(revision) +
         ";\n"
         "const char *V_STAG = " +
         c_string(tag) +
         ";\n"
         "const char *V_BRANCH = " +
         c_string(branch) +
         ";\n"
         "const bool V_MODIFIED = " +
         modified +
         ";\n"
         "const bool V_PRODUCTION_RELEASE = " +
         production +
         ";\n"
         "const uint32_t V_REVISION_0 = " +
         rev0 +
         ";\n"
         "const uint16_t V_REVISION_1 = " +
         rev1 +
         ";\n\n"
         "PARAM_GROUP_START(firmware)\n"
         "PARAM_ADD_CORE(PARAM_UINT32 | PARAM_RONLY, revision0, &V_REVISION_0)\n"
         "PARAM_ADD_CORE(PARAM_UINT16 | PARAM_RONLY, revision1, &V_REVISION_1)\n"
         "PARAM_ADD_CORE(PARAM_UINT8 | PARAM_RONLY, modified, &V_MODIFIED)\n"
         "PARAM_GROUP_STOP(firmware)\n";
}

namespace {

// The platform layer's C sources, sorted (firmware/sdk/platform/src/*.c).
std::vector<fs::path> platform_sources(const fs::path& platform_src) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(platform_src, ec)) return out;
  for (const auto& e : fs::directory_iterator(platform_src, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".c") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

// "undefined reference to `sym'" lines of the linker, each symbol once, with the object
// that needs it (relative to the build folder's obj/): GNU ld names it on the line before
// ("/usr/bin/ld: DIR/obj/src/x.c.o: in function `f':") or on the line itself
// ("DIR/obj/src/x.c.o:(.data+0x8): undefined reference to `y'").
std::vector<std::string> undefined_symbols(const std::string& log, const fs::path& work) {
  static const std::regex kInFunction(R"re(^(.*\.o): in function .*)re");
  static const std::regex kUndef(R"re(^(.*\.o)?[^`]*undefined reference to `([^']+)'.*)re");
  const std::string obj_dir = (work / "obj").string() + "/";
  auto relative = [&obj_dir](std::string o) {
    if (const auto at = o.find(obj_dir); at != std::string::npos) {
      o = o.substr(at + obj_dir.size());
    }
    if (o.size() > 2 && o.compare(o.size() - 2, 2, ".o") == 0) o.resize(o.size() - 2);
    return o;
  };
  std::vector<std::string> out;
  std::set<std::string> seen;
  std::istringstream in(log);
  std::string line, object;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, kInFunction)) {
      object = relative(m[1]);
      continue;
    }
    if (!std::regex_match(line, m, kUndef)) continue;
    const std::string user = m[1].matched ? relative(m[1]) : object;
    if (seen.insert(m[2]).second) {
      out.push_back("link: undefined symbol " + std::string(m[2]) +
                    (user.empty() ? "" : " (used by " + user + ")"));
    }
  }
  return out;
}

std::string default_firmware_cache_dir() {
  if (const char* c = std::getenv("CRAZYSIM_CACHE_DIR"); c && *c) {
    return (fs::path(c) / "firmware").string();
  }
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) {
    return (fs::path(x) / "crazysim" / "firmware").string();
  }
  if (const char* h = std::getenv("HOME"); h && *h) {
    return (fs::path(h) / ".cache" / "crazysim" / "firmware").string();
  }
  return "/tmp/crazysim-cache-" + std::to_string(getuid()) + "/firmware";
}

FirmwareBuildResult build_firmware(const std::string& checkout_text,
                                   const FirmwareBuildOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FirmwareBuildResult r;
  auto done = [&]() -> FirmwareBuildResult& {
    count(r);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  std::error_code ec;
  const fs::path root = fs::absolute(checkout_text, ec).lexically_normal();
  r.checkout = root.string();
  if (!fs::is_regular_file(root / "Kconfig", ec) || !fs::is_directory(root / "src", ec)) {
    r.errors.push_back(checkout_text + ": not a crazyflie-firmware checkout (no Kconfig and src/)");
    return done();
  }
  const std::string sdk = options.sdk_dir.empty() ? apps::find_sdk_dir() : options.sdk_dir;
  const fs::path platform = fs::path(sdk) / "platform" / "include";
  if (sdk.empty() || !fs::is_directory(platform, ec)) {
    r.errors.push_back("the simulation platform headers were not found (set CRAZYSIM_SDK_DIR)");
    return done();
  }

  // 1. The configuration, as `make <config>` and the build's silentoldconfig resolve it.
  Kconfig kconfig;
  kconfig.parse_file(root.string(), "Kconfig");
  fs::path config_file = options.config;
  if (!fs::is_regular_file(config_file, ec)) config_file = root / "configs" / options.config;
  if (!fs::is_regular_file(config_file, ec)) {
    r.errors.push_back(options.config + ": no such config (looked in configs/ too)");
    return done();
  }
  const std::string config_text = apps::read_file(config_file);
  kconfig.read_config_text(config_text, config_file.string());
  fs::path app_dir;
  apps::AppConfig app_config;
  if (!options.app_dir.empty()) {
    app_dir = fs::absolute(options.app_dir, ec).lexically_normal();
    if (!fs::is_directory(app_dir, ec)) {
      r.errors.push_back(options.app_dir + ": no such app folder");
      return done();
    }
    std::vector<std::string> app_errors;
    const fs::path app_config_file = app_dir / "app-config";
    app_config = apps::parse_app_config(
        fs::exists(app_config_file, ec) ? apps::read_file(app_config_file) : "", &app_errors);
    for (const auto& e : app_errors) r.errors.push_back(app_config_file.string() + ":" + e);
    for (const auto& [name, value] : app_config.values) {
      if (!kconfig.set_user_value(name + "=" + value))
        r.errors.push_back(app_config_file.string() + ": " + name +
                           ": no such Kconfig symbol in the checkout");
    }
  }
  for (const auto& s : options.set) {
    if (!kconfig.set_user_value(s)) r.errors.push_back("--set " + s + ": no such Kconfig symbol");
  }
  for (const auto& e : kconfig.errors()) r.errors.push_back(e);
  if (!r.errors.empty()) return done();
  const std::string autoconf = kconfig.autoconf_header();
  const auto config = kconfig.config_map();

  // 2. The sources: the Kbuild lists under the Makefile's objs-y (src, app_api).
  std::vector<std::string> kbuild_errors;
  std::vector<KbuildObject> objects =
      read_kbuild_tree(root.string(), "src", config, &kbuild_errors);
  if (fs::exists(root / "app_api" / "Kbuild", ec)) {
    auto more = read_kbuild_tree(root.string(), "app_api", config, &kbuild_errors);
    objects.insert(objects.end(), more.begin(), more.end());
  }
  apps::AppSources app_sources;
  if (!app_dir.empty()) {
    std::vector<std::string> app_errors;
    app_sources = apps::find_app_sources(app_dir.string(), app_config, &app_errors);
    for (const auto& e : app_errors) r.errors.push_back(app_dir.string() + ": " + e);
    for (const auto& f : app_sources.files)
      if (fs::path(f).extension() != ".c")
        r.errors.push_back(f +
                           ": an app built into a checkout is compiled as the firmware is, "
                           "in C (this source is C++)");
    if (!r.errors.empty()) return done();
  }
  const std::set<std::string> only(options.only.begin(), options.only.end());
  std::vector<std::string> to_compile;
  std::set<std::string> pending_compiled;
  for (const auto& o : objects) {
    FileOutcome f{FileOutcome::Skipped, o.source, ""};
    bool portable = false;
    for (const char* p : kPortable) portable = portable || under(o.source, p);
    for (const char* d : kSimulatedDeckSources) portable = portable || o.source == d;
    if (!o.enabled) {
      f.reason = "off in this configuration: " + o.condition;
    } else if (!o.has_source) {
      f.reason = o.made_of.empty()
                     ? "no source file for it in the checkout"
                     : "generated by the real build's scripts (made of " + o.made_of + ")";
    } else if (!portable) {
      for (const auto& fr : kOtherFolders) {
        if (under(o.source, fr.prefix)) {
          f.reason = fr.reason;
          break;
        }
      }
      if (f.reason.empty()) f.reason = "outside the portable folders";
    } else if (const char* why = policy_reason(hardware_sources(), o.source)) {
      f.reason = std::string("hardware: ") + why;
    } else if (!only.empty() && !only.count(o.source)) {
      f.reason = "not asked for (--only)";
    } else if (const char* why2 = policy_reason(pending_sources(), o.source);
               why2 && !options.try_pending) {
      f.reason = std::string("not yet: ") + why2;
    } else {
      f.kind = FileOutcome::Compiled;
      to_compile.push_back(o.source);
      if (why2) pending_compiled.insert(o.source);
    }
    r.files.push_back(f);
  }
  for (const auto& s : only) {
    if (std::none_of(objects.begin(), objects.end(),
                     [&](const KbuildObject& o) { return o.source == s; })) {
      r.errors.push_back(s + ": not a source the checkout's Kbuild files list");
    }
  }
  if (!r.errors.empty()) return done();

  // 3. The flags: the real build's (Makefile INCLUDES and -D defines, Makefile.kbuild's
  // KBUILD_CFLAGS/CPPFLAGS, -include autoconf.h) for the host.
  std::vector<std::string> includes, defines;
  makefile_flags(root, &includes, &defines);
  if (const auto it = config.find("CONFIG_DECK_LOCO_2D_POSITION_HEIGHT"); it != config.end()) {
    std::string v = it->second;
    if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);
    defines.push_back("-DDECK_LOCO_2D_POSITION_HEIGHT=" + v);
  }
  const char* cc_env = std::getenv("CC");
  const std::string cc = cc_env && *cc_env ? cc_env : "cc";
  std::string flags =
      "-std=gnu11 -O2 -g -fPIC -ffunction-sections -fdata-sections -fno-strict-aliasing "
      "-fno-math-errno -D__firmware__ -DCRAZYFLIE_FW -DCRAZYSIM_FIRMWARE=1";
  for (const auto& d : defines) flags += " " + apps::shell_quote(d);

  apps::Fnv h;
  h.add("crazysim-firmware-build-2");
  h.add(root.string());
  h.add(cc);
  h.add(flags);
  h.add(autoconf);
  for (const auto& s : to_compile) h.add(s);
  h.add(options.try_pending ? "try-pending" : "");
  hash_tree(root, h);
  if (!app_dir.empty()) {  // the app's every file, by content
    h.add("app " + app_dir.string());
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(app_dir, ec); it != fs::end(it);
         it.increment(ec))
      if (it->is_regular_file(ec)) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      h.add(fs::relative(f, app_dir).string());
      h.add(apps::read_file(f));
    }
  }
  hash_headers(fs::path(sdk) / "include", h);
  hash_headers(fs::path(sdk) / "platform", h);
  const fs::path cache =
      options.cache_dir.empty() ? default_firmware_cache_dir() : options.cache_dir;
  const fs::path final_dir = cache / h.hex();
  r.dir = final_dir.string();
  r.library = (final_dir / "libcrazyflie.a").string();
  r.autoconf = (final_dir / "include" / "generated" / "autoconf.h").string();
  const bool link = only.empty();
  const std::vector<fs::path> platform_srcs = platform_sources(fs::path(sdk) / "platform" / "src");
  if (fs::exists(final_dir / "manifest.txt", ec)) {
    r.files.clear();
    if (read_manifest(final_dir / "manifest.txt", r)) {
      r.ok = true;
      r.cached = true;
      if (link && fs::exists(final_dir / "firmware.so", ec)) {
        r.module = (final_dir / "firmware.so").string();
        r.platform_sources = static_cast<int>(platform_srcs.size()) + 1;
      }
      return done();
    }
  }

  // 4. Compile, in parallel, into a private folder renamed into place at the end.
  static std::atomic<int> counter{0};
  const fs::path work = cache / (h.hex() + ".tmp-" + std::to_string(getpid()) + "-" +
                                 std::to_string(counter.fetch_add(1)));
  fs::create_directories(work / "include" / "generated", ec);
  if (ec) {
    r.errors.push_back("cannot create " + work.string() + ": " + ec.message());
    return done();
  }
  std::ofstream(work / "include" / "generated" / "autoconf.h") << autoconf;
  std::string include_flags =
      "-include " + apps::shell_quote((work / "include/generated/autoconf.h").string());
  include_flags += " -include " + apps::shell_quote((platform / "crazysim_fw_prelude.h").string());
  include_flags += " -I" + apps::shell_quote(platform.string());
  for (const auto& i : includes) include_flags += " -I" + apps::shell_quote(i);
  include_flags += " -I" + apps::shell_quote((work / "include" / "generated").string());
  include_flags += " -I" + apps::shell_quote((fs::path(sdk) / "include").string());

  int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min(jobs, static_cast<int>(to_compile.size())));
  std::vector<std::string> logs(to_compile.size());
  std::vector<int> status(to_compile.size(), 0);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < to_compile.size(); i = next++) {
      const std::string& src = to_compile[i];
      const fs::path obj = work / "obj" / (src + ".o");
      std::error_code e2;
      fs::create_directories(obj.parent_path(), e2);
      const std::string cmd = "cd " + apps::shell_quote(root.string()) + " && " + cc + " " + flags +
                              " " + include_flags + " -c " + apps::shell_quote(src) + " -o " +
                              apps::shell_quote(obj.string());
      status[i] = apps::run_command(cmd, &logs[i]);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < to_compile.size(); ++i) at[to_compile[i]] = i;
  std::vector<std::string> archive;
  bool failed = false;
  for (auto& f : r.files) {
    if (f.kind != FileOutcome::Compiled) continue;
    const std::size_t i = at[f.source];
    r.log += logs[i];
    if (status[i] == 0) {
      archive.push_back((work / "obj" / (f.source + ".o")).string());
      continue;
    }
    f.kind = FileOutcome::Failed;
    const auto errs = apps::compiler_errors(logs[i]);
    f.reason = errs.empty() ? logs[i].substr(0, logs[i].find('\n')) : errs.front();
    if (!pending_compiled.count(f.source)) {
      failed = true;
      for (const auto& e : errs) r.errors.push_back(e);
      if (errs.empty()) r.errors.push_back(f.source + ": " + f.reason);
    }
  }
  if (!failed && !archive.empty()) {
    std::string cmd = "ar rcs " + apps::shell_quote((work / "libcrazyflie.a").string());
    for (const auto& o : archive) cmd += " " + apps::shell_quote(o);
    std::string out;
    if (apps::run_command(cmd, &out) != 0) {
      failed = true;
      r.errors.push_back("ar: " + out);
    }
  }
  // 5. The module: the checkout's objects, its generated version file and the platform
  // layer's sources (compiled with the checkout's flags), linked into one shared object.
  // --no-undefined proves the platform defines everything the firmware needs;
  // -Bsymbolic keeps the firmware's calls inside its own module (the crazysim executable
  // exports the apps' SDK functions under the same FreeRTOS names); the sections fragment
  // gives the tables' start and stop symbols; --wrap=assertFail lets the platform see every
  // failed ASSERT's expression and file:line before the firmware's own assertFail runs.
  if (!failed && link && !archive.empty()) {
    struct Extra {
      fs::path source, object;
      std::string flags;  // beyond the checkout's
      bool app = false;
    };
    std::vector<Extra> extra;
    const fs::path gen = work / "gen" / "crazysim_version.c";
    fs::create_directories(gen.parent_path(), ec);
    std::ofstream(gen) << version_source(root);
    extra.push_back({gen, work / "obj" / "crazysim" / "version.o", "", false});
    for (const auto& p : platform_srcs) {
      extra.push_back(
          {p, work / "obj" / "crazysim" / "platform" / (p.stem().string() + ".o"), "", false});
    }
    // The app's sources, with its Kbuild's ccflags-y and its own folders on the include
    // path, as an out-of-tree build compiles them beside the firmware's.
    for (const auto& src : app_sources.files) {
      const fs::path rel = fs::path(src).lexically_relative(app_dir);
      std::string app_flags = " -I" + apps::shell_quote(fs::path(src).parent_path().string()) +
                              " -I" + apps::shell_quote(app_dir.string());
      for (const auto& f : app_sources.cflags) app_flags += " " + apps::shell_quote(f);
      extra.push_back(
          {src, work / "obj" / "crazysim" / "app" / (rel.string() + ".o"), app_flags, true});
    }
    std::string link_log;
    for (const auto& x : extra) {
      fs::create_directories(x.object.parent_path(), ec);
      std::string out;
      const std::string cmd = "cd " + apps::shell_quote(root.string()) + " && " + cc + " " + flags +
                              " " + include_flags + x.flags + " -c " +
                              apps::shell_quote(x.source.string()) + " -o " +
                              apps::shell_quote(x.object.string());
      if (apps::run_command(cmd, &out) != 0) {
        failed = true;
        for (const auto& e : apps::compiler_errors(out)) r.errors.push_back(e);
        if (!x.app)
          r.errors.push_back("the platform layer does not compile against this checkout: " +
                             x.source.string());
      }
      link_log += out;
    }
    if (!failed) {
      std::string cmd =
          cc + " -shared -o " + apps::shell_quote((work / "firmware.so").string()) +
          " -Wl,--no-undefined -Wl,-Bsymbolic -Wl,--wrap=assertFail -Wl,-T," +
          apps::shell_quote(
              (fs::path(sdk) / "platform" / "src" / "crazysim_fw_sections.ld").string());
      for (const auto& o : archive) cmd += " " + apps::shell_quote(o);
      for (const auto& e : extra) cmd += " " + apps::shell_quote(e.object.string());
      cmd += " -lm";
      std::string out;
      if (apps::run_command(cmd, &out) != 0) {
        failed = true;
        auto undef = undefined_symbols(out, work);
        if (undef.empty()) undef.push_back("link: " + out.substr(0, out.find('\n')));
        r.errors.insert(r.errors.end(), undef.begin(), undef.end());
      }
      link_log += out;
    }
    r.log += link_log;
    r.platform_sources = static_cast<int>(
        std::count_if(extra.begin(), extra.end(), [](const Extra& x) { return !x.app; }));
  }
  std::ofstream(work / "build.log") << r.log;
  write_manifest(work / "manifest.txt", r);
  if (failed) {
    fs::remove_all(work, ec);
    return done();
  }
  fs::rename(work, final_dir, ec);
  if (ec) fs::remove_all(work, ec);  // another build of the same hash won the race
  r.ok = fs::exists(final_dir / "manifest.txt", ec);
  if (r.ok && link && fs::exists(final_dir / "firmware.so", ec)) {
    r.module = (final_dir / "firmware.so").string();
  }
  if (!r.ok) r.errors.push_back("the build's output is missing from " + final_dir.string());
  return done();
}

}  // namespace crazysim::rt::fwbuild
