// `check --last-failed REPORT.json`: fly again only what a previous JSON report did not
// pass: its failed and erroneous runs, every run of a seed group whose statistical
// expectation failed, and, from an incomplete report, the runs it did not fly. Runs are
// matched by file (the same file however its path was written, from the current folder) and
// variant. A run the report names that is not among the inputs is an error (exit 2): a
// rerun that silently flew nothing would pass.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace crazysim::cli {

class LastFailed {
 public:
  // Reads the report; none with a message in `error`.
  static std::optional<LastFailed> read(const std::string& path, std::string* error);

  // True when the run (file as given now, variant) is to fly again; marks it found.
  bool wants(const std::string& file, const std::string& variant);

  // How many runs (and seed groups) the report asks for.
  std::size_t size() const { return runs_.size() + groups_.size(); }

  // What the report asks for that no input matched ("a.scn [x=1]"), once every input was
  // offered to wants().
  std::vector<std::string> unmatched() const;

 private:
  using Key = std::pair<std::string, std::string>;  // canonical file, variant (or group)
  std::set<Key> runs_, groups_, found_runs_, found_groups_;
  std::vector<std::pair<Key, std::string>> labels_;  // as the report wrote the file
};

}  // namespace crazysim::cli
