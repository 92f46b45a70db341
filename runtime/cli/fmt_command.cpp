// `crazysim fmt FILE|DIR... [--check]`: lays scenario files out in the one canonical layout
// (dsl/formatter.h; docs/scenario-language.md, "Layout"). A folder means every .scn file
// under it, in path order. Without --check it rewrites the files that change and names
// them; with --check it changes nothing, names the files that are not formatted and exits
// 1 if there are any. A file that does not parse prints its located diagnostics, is left
// untouched and makes the exit code 2; an unreadable file too.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/formatter.h"
#include "dsl/reporter.h"
#include "dsl/source_file.h"
#include "runtime/cli/commands.h"

namespace crazysim::cli {

namespace {

namespace fs = std::filesystem;

struct FmtArgs {
  std::vector<std::string> paths;
  bool check = false;
};

// The files a path names: itself, or the .scn files under a folder, sorted.
bool collect(const std::string& path, std::vector<std::string>& out) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> found;
    for (fs::recursive_directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec) && it->path().extension() == ".scn")
        found.push_back(it->path().generic_string());
    if (ec) {
      std::fprintf(stderr, "%s: error: cannot list the folder: %s\n", path.c_str(),
                   ec.message().c_str());
      return false;
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
    return true;
  }
  if (!fs::exists(path, ec)) {
    std::fprintf(stderr, "%s: error: no such file or folder\n", path.c_str());
    return false;
  }
  out.push_back(path);
  return true;
}

bool read_all(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return false;
  text = s.str();
  return true;
}

int run_fmt(const FmtArgs& a) {
  std::vector<std::string> files;
  bool bad = false;
  for (const auto& p : a.paths) bad = !collect(p, files) || bad;
  int changed = 0, failed = 0;
  for (const auto& path : files) {
    std::string text;
    if (!read_all(path, text)) {
      std::fprintf(stderr, "%s: error: cannot read the file\n", path.c_str());
      ++failed;
      continue;
    }
    dsl::SourceFile file(path, text);
    dsl::Reporter reporter;
    std::optional<std::string> out = dsl::format_scenario(file, reporter);
    if (!out) {
      for (const auto& d : reporter.diagnostics())
        if (d.severity == dsl::Diagnostic::Severity::Error)
          std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
      std::fprintf(stderr, "%s: not formatted: it does not parse (left as it is)\n", path.c_str());
      ++failed;
      continue;
    }
    if (*out == text) continue;
    ++changed;
    if (a.check) {
      std::printf("%s: not formatted (crazysim fmt %s)\n", path.c_str(), path.c_str());
      continue;
    }
    // Written next to the file, then renamed over it: never half a file.
    const std::string tmp = path + ".fmt-tmp";
    {
      std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
      o << *out;
      o.close();
      if (!o) {
        std::fprintf(stderr, "%s: error: cannot write %s\n", path.c_str(), tmp.c_str());
        std::error_code ec;
        fs::remove(tmp, ec);
        ++failed;
        continue;
      }
    }
    std::error_code ec;
    fs::permissions(tmp, fs::status(path, ec).permissions(), ec);
    fs::rename(tmp, path, ec);
    if (ec) {
      std::fprintf(stderr, "%s: error: cannot replace the file: %s\n", path.c_str(),
                   ec.message().c_str());
      fs::remove(tmp, ec);
      ++failed;
      continue;
    }
    std::printf("%s: formatted\n", path.c_str());
  }
  if (bad || failed) return 2;
  if (a.check && changed) {
    std::fprintf(stderr, "crazysim fmt --check: %d of %zu file%s not formatted\n", changed,
                 files.size(), files.size() == 1 ? "" : "s");
    return 1;
  }
  return 0;
}

}  // namespace

void add_fmt_command(CLI::App& app, Runner& run) {
  auto a = std::make_shared<FmtArgs>();
  auto* cmd = app.add_subcommand(
      "fmt", "Lay scenario files out in the canonical layout (docs/scenario-language.md)");
  cmd->add_option("PATH", a->paths, "Scenario files, or folders (every .scn under them)")
      ->required();
  cmd->add_flag("--check", a->check,
                "Change nothing; name the files that are not formatted and exit 1 if any");
  cmd->callback([&run, a] { run = [a] { return run_fmt(*a); }; });
}

}  // namespace crazysim::cli
