#include "runtime/apps/app_config.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace crazysim::rt::apps {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool is_source(const fs::path& p) {
  const auto e = p.extension().string();
  return e == ".c" || e == ".cpp" || e == ".cc" || e == ".cxx";
}

// The source for object `obj` ("x.o") in `dir`: the file x.c, x.cpp, x.cc. A name with a
// NUL byte names none (the system would read it cut at the NUL: a folder, another file).
std::string source_for(const fs::path& dir, const std::string& obj) {
  const std::string stem = obj.substr(0, obj.size() - 2);
  if (stem.find('\0') != std::string::npos) return "";
  for (const char* ext : {".c", ".cpp", ".cc", ".cxx"}) {
    std::error_code ec;
    if (fs::is_regular_file(dir / (stem + ext), ec)) return (dir / (stem + ext)).string();
  }
  return "";
}

// One Kbuild file: `obj-y += a.o b/`, `obj-$(CONFIG_X) += ...`, `ccflags-y += -DFOO`.
// `read` holds the folders read so far: a folder listed again (`obj-y += ./`, a subfolder
// naming its parent) is an error, not a second reading (they multiplied: `./ ./` read the
// folder 2^16 times).
void read_kbuild(const fs::path& dir, const AppConfig& config, AppSources& out,
                 std::vector<std::string>* errors, int depth, std::set<std::string>& read) {
  if (depth > 16) return;
  std::error_code ec;
  const fs::path key = fs::weakly_canonical(dir, ec);
  read.insert(ec ? dir.lexically_normal().string() : key.string());
  std::istringstream in(read_file(dir / "Kbuild"));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto op = line.find("+=");
    const auto eq = line.find(":=");
    const auto at = op != std::string::npos ? op : eq;
    if (at == std::string::npos) continue;
    std::string var = trim(line.substr(0, at));
    std::istringstream items(line.substr(at + 2));
    const bool cflags = var == "ccflags-y" || var == "EXTRA_CFLAGS" || var == "cflags-y";
    if (var.rfind("obj-$(", 0) == 0 && var.back() == ')') {
      const std::string name = var.substr(6, var.size() - 7);
      var = config.enabled(name) ? "obj-y" : "obj-n";
    }
    if (!cflags && var != "obj-y") continue;
    std::string item;
    while (items >> item) {
      if (item.find('\0') != std::string::npos) {
        if (errors) {
          errors->push_back((dir / "Kbuild").string() + ":" + std::to_string(n) +
                            ": a NUL byte in a name");
        }
        continue;
      }
      if (cflags) {
        // Include paths are relative to the app's folder in the firmware's build.
        if (item.rfind("-I", 0) == 0 && item.size() > 2 && item[2] != '/') {
          item = "-I" + (dir / item.substr(2)).lexically_normal().string();
        }
        out.cflags.push_back(item);
      } else if (item.back() == '/') {
        const fs::path sub = dir / item.substr(0, item.size() - 1);
        const fs::path sub_key = fs::weakly_canonical(sub, ec);
        if (read.count(ec ? sub.lexically_normal().string() : sub_key.string())) {
          if (errors) {
            errors->push_back((dir / "Kbuild").string() + ":" + std::to_string(n) + ": `" + item +
                              "` is a folder already read");
          }
        } else if (fs::is_regular_file(sub / "Kbuild", ec)) {
          read_kbuild(sub, config, out, errors, depth + 1, read);
        } else if (errors) {
          errors->push_back((dir / "Kbuild").string() + ":" + std::to_string(n) + ": `" + item +
                            "` has no Kbuild file");
        }
      } else if (item.size() > 2 && item.compare(item.size() - 2, 2, ".o") == 0) {
        const std::string src = source_for(dir, item);
        if (!src.empty()) {
          out.files.push_back(src);
        } else if (errors) {
          errors->push_back((dir / "Kbuild").string() + ":" + std::to_string(n) +
                            ": no source for `" + item + "` (looked for .c, .cpp, .cc)");
        }
      }
    }
  }
}

}  // namespace

AppConfig parse_app_config(const std::string& text, std::vector<std::string>* errors) {
  AppConfig c;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto eq = t.find('=');
    if (eq == std::string::npos || t.rfind("CONFIG_", 0) != 0) {
      if (errors) errors->push_back(std::to_string(n) + ": expected CONFIG_NAME=value");
      continue;
    }
    c.values[trim(t.substr(0, eq))] = trim(t.substr(eq + 1));
  }
  return c;
}

AppSources find_app_sources(const std::string& dir_text, const AppConfig& config,
                            std::vector<std::string>* errors) {
  AppSources out;
  const fs::path dir(dir_text);
  if (fs::exists(dir / "Kbuild")) {
    std::set<std::string> read;
    read_kbuild(dir, config, out, errors, 0, read);
  } else if (fs::exists(dir / "src")) {
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir / "src")) {
      if (e.is_regular_file() && is_source(e.path())) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    out.files = files;
  }
  if (out.files.empty() && errors && errors->empty()) {
    errors->push_back(dir_text + ": no sources (an app has src/*.c or a Kbuild listing them)");
  }
  return out;
}

std::string autoconf_header(const AppConfig& config) {
  std::string s = "/* Generated by crazysim from the app's app-config. */\n";
  for (const auto& [name, value] : config.values) {
    if (value == "n" || value.empty()) continue;
    s += "#define " + name + " " + (value == "y" ? std::string("1") : value) + "\n";
  }
  return s;
}

}  // namespace crazysim::rt::apps
