// Where a command's reports go, checked before any run flies: a report whose folder is
// missing or not writable fails at once (exit 2) rather than after the whole suite; "-" is
// the standard output (at most one report there, and then the human text goes to stderr so
// that stdout stays parseable).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace crazysim::cli {

// A report option and its value, e.g. {"--json", "out/all.json"}; an empty value is unused.
struct ReportPath {
  std::string option;
  std::string path;
};

// Every problem with the destinations ("--json out/x.json: the folder 'out' does not
// exist"); empty when every report can be written.
std::vector<std::string> report_path_problems(const std::vector<ReportPath>& reports);

// True when a report goes to the standard output.
bool to_stdout(const std::string& path);

// Where the human text goes: stderr when a report goes to stdout, else stdout.
std::FILE* human_stream(const std::vector<ReportPath>& reports);

// Writes a report to its path or, for "-", to stdout; false with a message in `error`.
bool write_report_text(const std::string& path, const std::string& text, std::string* error);

}  // namespace crazysim::cli
