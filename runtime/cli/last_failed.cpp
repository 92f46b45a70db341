#include "runtime/cli/last_failed.h"

#include <filesystem>
#include <system_error>

#include "runtime/report/json_report.h"
#include "runtime/report/seed_statistics.h"
#include "runtime/report/suite_outcome.h"

namespace crazysim::cli {
namespace {

std::string canonical(const std::string& file) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(file, ec);
  return ec ? std::filesystem::path(file).lexically_normal().generic_string() : p.generic_string();
}

std::string label(const std::string& file, const std::string& variant) {
  return variant.empty() ? file : file + " [" + variant + "]";
}

}  // namespace

std::optional<LastFailed> LastFailed::read(const std::string& path, std::string* error) {
  std::string text, why;
  if (!rt::report::read_text_file(path, &text, &why)) {
    *error = "--last-failed: " + why;
    return std::nullopt;
  }
  rt::report::ParsedJsonReport report = rt::report::parse_json_report(text);
  if (!report.error.empty()) {
    *error = "--last-failed " + path + ": " + report.error;
    return std::nullopt;
  }
  LastFailed lf;
  auto add = [&lf](std::set<Key>& into, const std::string& file, const std::string& variant,
                   const std::string& shown) {
    Key k{canonical(file), variant};
    if (into.insert(k).second) lf.labels_.emplace_back(k, shown);
  };
  for (const auto& r : report.runs)
    if (r.verdict == rt::Verdict::Fail || r.verdict == rt::Verdict::Error)
      add(lf.runs_, r.file, r.variant, label(r.file, r.variant));
  for (const auto& s : rt::report::seed_statistics(report.runs))
    if (s.verdict == rt::Verdict::Fail)
      add(lf.groups_, s.file, s.group, label(s.file, s.group) + " (over seeds)");
  if (report.suite)
    for (const auto& r : report.suite->not_flown)
      add(lf.runs_, r.file, r.variant, label(r.file, r.variant) + " (not flown)");
  return lf;
}

bool LastFailed::wants(const std::string& file, const std::string& variant) {
  const std::string c = canonical(file);
  Key run{c, variant}, group{c, rt::report::seed_group(variant)};
  bool want = false;
  if (runs_.count(run)) {
    found_runs_.insert(run);
    want = true;
  }
  if (groups_.count(group)) {
    found_groups_.insert(group);
    want = true;
  }
  return want;
}

std::vector<std::string> LastFailed::unmatched() const {
  std::vector<std::string> out;
  for (const auto& [key, shown] : labels_)
    if (!found_runs_.count(key) && !found_groups_.count(key)) out.push_back(shown);
  return out;
}

}  // namespace crazysim::cli
