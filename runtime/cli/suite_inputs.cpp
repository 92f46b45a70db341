#include "runtime/cli/suite_inputs.h"

#include <glob.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <system_error>

#include "runtime/apps/build_tools.h"

namespace crazysim::cli {
namespace {

namespace fs = std::filesystem;

bool has_glob_chars(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

bool is_scenario_name(const fs::path& p) {
  std::string name = p.filename().string();
  return p.extension() == ".scn" && !name.empty() && name[0] != '_';
}

// Every scenario below `dir`, sorted by path so that the order never depends on the
// file system.
std::vector<std::string> scenarios_below(const std::string& dir, std::string& error) {
  std::vector<std::string> out;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) {
    error = "cannot read directory '" + dir + "': " + ec.message();
    return out;
  }
  for (; it != end; it.increment(ec)) {
    if (ec) {
      error = "cannot read directory '" + dir + "': " + ec.message();
      break;
    }
    std::error_code fec;
    if (it->is_regular_file(fec) && is_scenario_name(it->path()))
      out.push_back(it->path().generic_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

ExpandedInputs expand_inputs(const std::vector<std::string>& inputs) {
  ExpandedInputs result;
  std::set<std::string> seen;
  auto add = [&](const std::string& file) {
    std::string key = fs::path(file).lexically_normal().generic_string();
    if (seen.insert(key).second) result.files.push_back(file);
  };
  auto add_path = [&](const std::string& path, bool from_glob) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::string error;
      std::vector<std::string> found = scenarios_below(path, error);
      if (!error.empty()) result.errors.push_back(error);
      if (found.empty() && error.empty() && !from_glob)
        result.errors.push_back("no .scn files below '" + path + "'");
      for (const auto& f : found) add(f);
    } else {
      add(path);  // a missing file is reported when it is loaded, with its name
    }
  };
  for (const auto& in : inputs) {
    if (has_glob_chars(in) && !fs::exists(in)) {
      glob_t g{};
      int rc = glob(in.c_str(), 0, nullptr, &g);
      if (rc == GLOB_NOMATCH || (rc == 0 && g.gl_pathc == 0)) {
        result.errors.push_back("nothing matches '" + in + "'");
      } else if (rc != 0) {
        result.errors.push_back("cannot expand '" + in + "'");
      } else {
        std::vector<std::string> matches(g.gl_pathv, g.gl_pathv + g.gl_pathc);
        std::sort(matches.begin(), matches.end());
        for (const auto& m : matches) {
          std::error_code ec;
          if (!fs::is_directory(m, ec) && !is_scenario_name(m)) continue;  // "_x.scn", "notes.txt"
          add_path(m, true);
        }
      }
      globfree(&g);
      continue;
    }
    add_path(in, false);
  }
  result.keys = shard_keys(result.files);
  return result;
}

std::string content_hash(const std::string& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return "";
  rt::apps::Fnv h;
  h.add(rt::apps::read_file(file));
  return "fnv1a64:" + h.hex();
}

std::vector<std::string> shard_keys(const std::vector<std::string>& files) {
  std::vector<fs::path> absolute;
  for (const auto& f : files) {
    std::error_code ec;
    fs::path a = fs::absolute(f, ec);
    absolute.push_back((ec ? fs::path(f) : a).lexically_normal());
  }
  // The suite's root: the deepest folder that holds every file.
  fs::path root;
  for (std::size_t i = 0; i < absolute.size(); ++i) {
    const fs::path dir = absolute[i].parent_path();
    if (i == 0) {
      root = dir;
      continue;
    }
    fs::path common;
    auto a = root.begin(), b = dir.begin();
    for (; a != root.end() && b != dir.end() && *a == *b; ++a, ++b) common /= *a;
    root = common;
  }
  std::vector<std::string> keys;
  for (const auto& a : absolute) keys.push_back(a.lexically_relative(root).generic_string());
  return keys;
}

std::optional<Shard> parse_shard(const std::string& text) {
  auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) return std::nullopt;
  auto number = [](const std::string& s) -> std::optional<long> {
    if (s.empty() || s.size() > 9 ||
        !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return std::strtol(s.c_str(), nullptr, 10);
  };
  auto k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *k < 1 || *k > *n) return std::nullopt;
  return Shard{static_cast<int>(*k), static_cast<int>(*n)};
}

std::uint64_t run_hash(const std::string& file, const std::string& variant) {
  std::uint64_t h = 1469598103934665603ULL;
  auto feed = [&h](unsigned char c) {
    h ^= c;
    h *= 1099511628211ULL;
  };
  for (char c : file) feed(static_cast<unsigned char>(c));
  feed(0);
  for (char c : variant) feed(static_cast<unsigned char>(c));
  // FNV's low bits are weak for similar names; a finaliser spreads them over the shards.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

bool in_shard(const Shard& shard, const std::string& file, const std::string& variant) {
  if (shard.count <= 1) return true;
  return run_hash(file, variant) % static_cast<std::uint64_t>(shard.count) ==
         static_cast<std::uint64_t>(shard.index - 1);
}

}  // namespace crazysim::cli
