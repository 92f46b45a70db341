#include "runtime/fwbuild/kbuild.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace crazysim::rt::fwbuild {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// $(CONFIG_X) -> its value ("" when unset); other variables are left empty too.
std::string expand(const std::string& s, const std::map<std::string, std::string>& config) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '(') {
      const auto close = s.find(')', i);
      if (close == std::string::npos) break;
      const std::string name = s.substr(i + 2, close - i - 2);
      auto it = config.find(name);
      if (it != config.end()) out += it->second;
      i = close;
    } else {
      out += s[i];
    }
  }
  return out;
}

// `ifeq (A,B)` / `ifneq (A,B)`: does it hold?
bool condition_holds(const std::string& line, const std::map<std::string, std::string>& config) {
  const bool neq = line.rfind("ifneq", 0) == 0;
  std::string rest = trim(line.substr(neq ? 5 : 4));
  if (rest.size() >= 2 && rest.front() == '(' && rest.back() == ')') {
    rest = rest.substr(1, rest.size() - 2);
  }
  const auto comma = rest.find(',');
  if (comma == std::string::npos) return false;
  const std::string a = trim(expand(rest.substr(0, comma), config));
  const std::string b = trim(expand(rest.substr(comma + 1), config));
  return neq ? a != b : a == b;
}

struct Walker {
  const fs::path root;
  const std::map<std::string, std::string>& config;
  std::vector<std::string>* errors;
  std::vector<KbuildObject> out;

  void walk(const fs::path& dir, const std::string& off_because, int depth) {
    if (depth > 20) return;
    const fs::path kbuild = root / dir / "Kbuild";
    std::ifstream in(kbuild);
    if (!in) {
      if (errors) errors->push_back((dir / "Kbuild").string() + ": missing");
      return;
    }
    std::map<std::string, std::string> composite;             // "version" -> "version_gen.o"
    std::vector<std::pair<std::string, std::string>> listed;  // (var, items) in order
    std::vector<int> listed_line;
    std::vector<bool> active{true};
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (!line.empty() && line[0] == '\t') continue;  // a recipe
      line = trim(line.substr(0, line.find('#')));
      if (line.empty()) continue;
      if (line.rfind("ifeq", 0) == 0 || line.rfind("ifneq", 0) == 0) {
        active.push_back(active.back() && condition_holds(line, config));
        continue;
      }
      if (line == "else") {
        if (active.size() > 1) active.back() = !active.back() && active[active.size() - 2];
        continue;
      }
      if (line == "endif") {
        if (active.size() > 1) active.pop_back();
        continue;
      }
      if (!active.back()) continue;
      auto at = line.find("+=");
      if (at == std::string::npos) at = line.find(":=");
      if (at == std::string::npos) continue;  // a rule or something else
      const std::string var = trim(line.substr(0, at));
      const std::string items = trim(line.substr(at + 2));
      if (var.size() > 5 && var.compare(var.size() - 5, 5, "-objs") == 0) {
        composite[var.substr(0, var.size() - 5)] = items;
        continue;
      }
      if (var.rfind("obj-", 0) != 0) continue;
      listed.push_back({var, items});
      listed_line.push_back(n);
    }
    for (std::size_t k = 0; k < listed.size(); ++k) {
      const std::string& var = listed[k].first;
      std::string why_off = off_because;
      if (why_off.empty() && var != "obj-y") {
        if (var.rfind("obj-$(", 0) == 0 && var.back() == ')') {
          const std::string name = var.substr(6, var.size() - 7);
          auto it = config.find(name);
          if (it == config.end() || it->second != "y") why_off = name + " is not set";
        } else {
          why_off = var + " is not built";
        }
      }
      std::istringstream items(listed[k].second);
      std::string item;
      while (items >> item) {
        const std::string at = (dir / "Kbuild").string() + ":" + std::to_string(listed_line[k]);
        if (item.back() == '/') {
          const fs::path sub = dir / item.substr(0, item.size() - 1);
          if (fs::exists(root / sub / "Kbuild")) {
            walk(sub, why_off.empty() ? "" : "in " + item + " (" + why_off + ")", depth + 1);
          } else if (errors) {
            errors->push_back(at + ": `" + item + "` has no Kbuild file");
          }
          continue;
        }
        if (item.size() < 3 || item.compare(item.size() - 2, 2, ".o") != 0) continue;
        KbuildObject o;
        o.listed_at = at;
        o.enabled = why_off.empty();
        o.condition = why_off;
        const std::string stem = item.substr(0, item.size() - 2);
        auto comp = composite.find(stem);
        if (comp != composite.end()) o.made_of = comp->second;
        o.source = (dir / (stem + ".o")).string();
        for (const char* ext : {".c", ".S", ".cpp"}) {
          if (fs::exists(root / dir / (stem + ext))) {
            o.source = (dir / (stem + ext)).string();
            o.has_source = true;
            break;
          }
        }
        out.push_back(o);
      }
    }
  }
};

}  // namespace

std::vector<KbuildObject> read_kbuild_tree(const std::string& root, const std::string& dir,
                                           const std::map<std::string, std::string>& config,
                                           std::vector<std::string>* errors) {
  Walker w{fs::path(root), config, errors, {}};
  w.walk(fs::path(dir), "", 0);
  return w.out;
}

}  // namespace crazysim::rt::fwbuild
