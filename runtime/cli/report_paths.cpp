#include "runtime/cli/report_paths.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "runtime/report/suite_outcome.h"

namespace crazysim::cli {

bool to_stdout(const std::string& path) { return path == "-"; }

std::vector<std::string> report_path_problems(const std::vector<ReportPath>& reports) {
  namespace fs = std::filesystem;
  std::vector<std::string> problems;
  const ReportPath* on_stdout = nullptr;
  for (const auto& r : reports) {
    if (r.path.empty()) continue;
    if (to_stdout(r.path)) {
      if (on_stdout)
        problems.push_back(r.option + " -: " + on_stdout->option +
                           " already writes to the standard output (only one report can)");
      on_stdout = &r;
      continue;
    }
    const std::string where = r.option + " " + r.path;
    std::error_code ec;
    if (fs::is_directory(r.path, ec)) {
      problems.push_back(where + ": is a folder, not a file");
      continue;
    }
    fs::path folder = fs::path(r.path).parent_path();
    if (folder.empty()) folder = ".";
    if (!fs::is_directory(folder, ec)) {
      problems.push_back(where + ": the folder '" + folder.string() + "' does not exist");
      continue;
    }
    if (fs::exists(r.path, ec) ? access(r.path.c_str(), W_OK) != 0
                               : access(folder.c_str(), W_OK | X_OK) != 0)
      problems.push_back(where + ": not writable");
  }
  return problems;
}

std::FILE* human_stream(const std::vector<ReportPath>& reports) {
  for (const auto& r : reports)
    if (to_stdout(r.path)) return stderr;
  return stdout;
}

bool write_report_text(const std::string& path, const std::string& text, std::string* error) {
  if (!to_stdout(path)) return rt::report::write_text_file(path, text, error);
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    *error = "cannot write the report to the standard output";
    return false;
  }
  return true;
}

}  // namespace crazysim::cli
