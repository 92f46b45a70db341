#include "tests/docs/markdown.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace crazysim::docs {
namespace fs = std::filesystem;

std::vector<Block> fenced_blocks(const std::string& markdown) {
  std::vector<Block> blocks;
  std::istringstream in(markdown);
  std::string line;
  int n = 0;
  bool open = false;
  std::size_t indent = 0;  // of the opening fence: a block inside a list item is indented
  while (std::getline(in, line)) {
    ++n;
    std::size_t lead = line.find_first_not_of(' ');
    // As in CommonMark, a fence's info string has no backtick (a line that starts with a code
    // span is text).
    bool fence = lead != std::string::npos && line.compare(lead, 3, "```") == 0 &&
                 (open || line.find('`', lead + 3) == std::string::npos ||
                  line.find_first_not_of('`', lead) == std::string::npos);
    if (fence) {
      if (open) {
        open = false;
      } else {
        std::string tag = line.substr(lead + 3);
        while (!tag.empty() && tag.back() == ' ') tag.pop_back();
        blocks.push_back({tag, "", n + 1});
        open = true;
        indent = lead;
      }
      continue;
    }
    if (!open) continue;
    std::size_t cut = std::min(indent, line.find_first_not_of(' ') == std::string::npos
                                           ? line.size()
                                           : line.find_first_not_of(' '));
    blocks.back().text += line.substr(cut) + "\n";
  }
  return blocks;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string source_dir() { return CRAZYSIM_SOURCE_DIR; }

std::vector<std::string> lab_dirs() {
  std::vector<std::string> labs;
  for (const auto& e : fs::directory_iterator(source_dir() + "/tutorials")) {
    std::string name = e.path().filename().string();
    if (e.is_directory() && name.rfind("lab", 0) == 0) labs.push_back("tutorials/" + name);
  }
  std::sort(labs.begin(), labs.end());
  return labs;
}

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string scratch_dir(const std::string& name) {
  fs::path dir = fs::path(BINARY_DIR) / "docs_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir / ".bin");
  for (const char* d : {"tutorials", "scenarios", "docs"})
    fs::create_directory_symlink(fs::path(source_dir()) / d, dir / d);
  fs::create_symlink(CRAZYSIM_BINARY, dir / ".bin" / "crazysim");
  return dir.string();
}

namespace {

// The environment that gives a command the vendored cflib: "" when there is none.
std::string cflib_environment() {
  const std::string vendor = CRAZYSIM_VENDOR_DIR, python = CRAZYSIM_PYTHON3;
  if (vendor.empty() || python.empty() || !fs::is_directory(vendor + "/cflib/cflib")) return "";
  return "export PYTHON=" + shell_quote(python) +
         " PYTHONPATH=" + shell_quote(vendor + "/cflib:" + vendor + "/cflib-shim") + "; ";
}

CommandResult run_shell(const std::string& script) {
  std::string full = "bash -c " + shell_quote(script) + " 2>&1";
  CommandResult r;
  FILE* p = popen(full.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t got;
  while ((got = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, got);
  int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> cflib_flights(const std::string& lab) {
  std::vector<std::pair<std::string, std::string>> flights;
  const std::string marker = "\n# --- graded below: do not edit ---\n",
                    flown = "\n# flown by cflib: ";
  for (const auto& e : fs::directory_iterator(source_dir() + "/" + lab)) {
    if (!e.is_regular_file() || e.path().extension() != ".scn") continue;
    const std::string text = read_file(e.path().string());
    const auto block = text.find(marker);
    if (block == std::string::npos) continue;
    const auto at = text.find(flown, block);
    if (at == std::string::npos) continue;
    const auto begin = at + flown.size();
    std::string script = text.substr(begin, text.find('\n', begin) - begin);
    while (!script.empty() && (script.back() == ' ' || script.back() == '\r')) script.pop_back();
    flights.emplace_back(e.path().filename().string(), script);
  }
  std::sort(flights.begin(), flights.end());
  return flights;
}

std::string cflib_missing() {
  static const std::string why = [] {
    const std::string vendor = CRAZYSIM_VENDOR_DIR;
    if (std::string(CRAZYSIM_PYTHON3).empty()) return std::string("no /usr/bin/python3");
    if (cflib_environment().empty())
      return "no cflib: the build's CRAZYSIM_VENDOR_DIR (" + vendor +
             ") has no cflib/ (a clone without ../shared; tutorials/lab10-cflib/README.md says "
             "how to get cflib)";
    const CommandResult r =
        run_shell(cflib_environment() +
                  "\"$PYTHON\" -c 'import cflib.crtp; from cflib.crazyflie.swarm import Swarm'");
    if (r.exit_code != 0)
      return "cflib cannot be imported (.ci/setup installs its modules): " + r.output;
    return std::string();
  }();
  return why;
}

CommandResult run_in(const std::string& dir, const std::string& command, int previous_exit) {
  // A CI engine's shard variables would shard every `crazysim check` (runtime/cli/ci_shard.h).
  std::string script =
      "unset CI_NODE_INDEX CI_NODE_TOTAL TEST_SHARD_INDEX TEST_TOTAL_SHARDS "
      "TEST_SHARD_STATUS_FILE JOB_COMPLETION_INDEX CRAZYSIM_SHARD_TOTAL "
      "SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN "
      "SLURM_ARRAY_TASK_STEP; " +
      cflib_environment() + "cd " + shell_quote(dir) +
      " && export PATH=" + shell_quote(dir + "/.bin") + ":\"$PATH\" && (exit " +
      std::to_string(previous_exit) + "); " + command;
  return run_shell(script);
}

namespace {

std::string without_wall_clock(const std::string& line) {
  static const std::regex simulated_in("simulated in [0-9.]+ s");
  static const std::regex real_time("[0-9.]+x real time");
  static const std::regex of_runs("\\([0-9.]+ s of runs\\)");
  std::string s = std::regex_replace(line, simulated_in, "simulated in # s");
  s = std::regex_replace(s, of_runs, "(# s of runs)");
  s = std::regex_replace(s, real_time, "#x real time");
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

struct Token {
  bool number = false;
  std::string text;
};

// Text and numbers: a number starts at a digit (or a sign before one) that does not follow
// a letter, digit, '_' or '.', so that `cf13` and `lab1` stay text.
std::vector<Token> tokens(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  auto is_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  while (i < s.size()) {
    bool starts = false;
    std::size_t j = i;
    bool after_word = i > 0 && (is_word(s[i - 1]) || s[i - 1] == '.');
    if (!after_word) {
      if ((s[i] == '+' || s[i] == '-') && i + 1 < s.size() && std::isdigit(s[i + 1])) {
        starts = true;
        j = i + 1;
      } else if (std::isdigit(static_cast<unsigned char>(s[i]))) {
        starts = true;
      }
    }
    if (starts) {
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      if (j + 1 < s.size() && s[j] == '.' && std::isdigit(static_cast<unsigned char>(s[j + 1]))) {
        ++j;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      }
      out.push_back({true, s.substr(i, j - i)});
      i = j;
      continue;
    }
    if (out.empty() || out.back().number) out.push_back({false, ""});
    out.back().text += s[i++];
  }
  return out;
}

bool numbers_match(const std::string& e, const std::string& a) {
  if (e.find('.') == std::string::npos) return e == a;  // counts, lines, ids: exact
  if ((e[0] == '+' || e[0] == '-' || a[0] == '+' || a[0] == '-') && e[0] != a[0]) return false;
  double x = std::strtod(e.c_str(), nullptr), y = std::strtod(a.c_str(), nullptr);
  return std::fabs(x - y) <= 0.1 * std::max(std::fabs(x), std::fabs(y)) + 0.01;
}

}  // namespace

bool line_matches(const std::string& expected, const std::string& actual) {
  std::vector<Token> e = tokens(without_wall_clock(expected));
  std::vector<Token> a = tokens(without_wall_clock(actual));
  if (e.size() != a.size()) return false;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i].number != a[i].number) return false;
    if (e[i].number ? !numbers_match(e[i].text, a[i].text) : e[i].text != a[i].text) return false;
  }
  return true;
}

bool transcript_matches(const std::string& expected, const std::string& actual,
                        std::string* missing) {
  std::vector<std::string> lines;
  std::istringstream in(actual);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::size_t at = 0;
  std::istringstream want(expected);
  for (std::string w; std::getline(want, w);) {
    if (w.find_first_not_of(" \t") == std::string::npos || w == "...") continue;
    std::size_t k = at;
    while (k < lines.size() && !line_matches(w, lines[k])) ++k;
    if (k == lines.size()) {
      if (missing) *missing = w;
      return false;
    }
    at = k + 1;
  }
  return true;
}

}  // namespace crazysim::docs
