// `crazysim merge A.json B.json ... [--json ALL.json] [--junit ALL.xml]`: joins the JSON
// reports of the shards of a suite into one, in report order, exactly as one unsharded
// run would have written it (timing aside). A run found in two reports (overlapping
// shards) is an error, and so are shards that do not cover their suite exactly once (their
// reports' "suite": shard K/N and the input list), and so is an incomplete report (a signal
// stopped its shard: runs are missing). The statistical expectations over seed sweeps
// are recomputed from the merged runs (`check --shard` keeps each seed group on one shard, so each
// shard's report judges them too, and the merged report says the same). Exit code: 2 on unreadable
// or overlapping input, else that of the merged runs, as `check` gives it (2 any error, 1 any fail,
// statistical ones too, 5 any run that judged nothing unless --allow-empty, 0). "-" writes a
// report to stdout (the summary then goes to stderr).
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "runtime/cli/commands.h"
#include "runtime/cli/report_paths.h"
#include "runtime/report/json_report.h"
#include "runtime/report/junit_report.h"
#include "runtime/report/run_order.h"
#include "runtime/report/suite_outcome.h"
#include "runtime/report/terminal_text.h"

namespace crazysim::cli {
namespace {

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string json_path;
  std::string junit_path;
  bool quiet = false;
  bool allow_empty = false;
};

// The shards must be one suite's, K = 1..N each once, or the merged report would pass a
// suite with files missing (a lost shard) or flown twice. Reports written without a
// manifest (before it existed) are merged as they are, but not mixed with ones that have it.
bool covers_the_suite_once(
    const std::vector<std::pair<std::string, rt::report::SuiteManifest>>& manifests,
    const std::vector<std::string>& without_manifest) {
  if (manifests.empty()) return true;
  if (!without_manifest.empty()) {
    std::fprintf(stderr,
                 "crazysim merge: %s has no \"suite\" (shard and inputs): it cannot be checked "
                 "against the other shards; write it again with this crazysim\n",
                 without_manifest.front().c_str());
    return false;
  }
  const auto& [first_path, first] = manifests.front();
  bool ok = true;
  std::map<int, std::string> by_index;
  for (const auto& [path, m] : manifests) {
    if (m.shard_count != first.shard_count) {
      std::fprintf(stderr, "crazysim merge: %s is shard %d/%d but %s is of %d shards\n",
                   path.c_str(), m.shard_index, m.shard_count, first_path.c_str(),
                   first.shard_count);
      ok = false;
      continue;
    }
    if (m.inputs != first.inputs) {
      std::fprintf(stderr,
                   "crazysim merge: %s and %s are shards of different suites (their input lists "
                   "differ: %zu and %zu files)\n",
                   path.c_str(), first_path.c_str(), m.inputs.size(), first.inputs.size());
      ok = false;
      continue;
    }
    if (m.split != first.split) {
      std::fprintf(stderr,
                   "crazysim merge: %s and %s split the suite differently (%s and %s): a file "
                   "could fall between them\n",
                   path.c_str(), first_path.c_str(), m.split.empty() ? "by hash" : m.split.c_str(),
                   first.split.empty() ? "by hash" : first.split.c_str());
      ok = false;
      continue;
    }
    if (m.hashes != first.hashes) {
      // The same names, other bytes: the checkouts differed, the shards judged other files.
      std::string changed;
      int n = 0;
      for (std::size_t i = 0; i < m.inputs.size(); ++i) {
        const std::string a = i < m.hashes.size() ? m.hashes[i] : "none";
        const std::string b = i < first.hashes.size() ? first.hashes[i] : "none";
        if (a == b) continue;
        if (n++ < 5) changed += (changed.empty() ? "" : ", ") + m.inputs[i];
      }
      if (n > 5) changed += ", ...";
      std::fprintf(stderr,
                   "crazysim merge: %s and %s flew different contents of %d file%s (%s): the "
                   "files changed between the shards\n",
                   path.c_str(), first_path.c_str(), n, n == 1 ? "" : "s", changed.c_str());
      ok = false;
      continue;
    }
    if (m.selection != first.selection) {
      std::fprintf(
          stderr, "crazysim merge: %s and %s chose different runs of the suite (%s and %s)\n",
          path.c_str(), first_path.c_str(), m.selection.empty() ? "every run" : m.selection.c_str(),
          first.selection.empty() ? "every run" : first.selection.c_str());
      ok = false;
      continue;
    }
    auto [it, fresh] = by_index.emplace(m.shard_index, path);
    if (!fresh) {
      std::fprintf(stderr, "crazysim merge: shard %d/%d is given twice (%s and %s)\n",
                   m.shard_index, m.shard_count, it->second.c_str(), path.c_str());
      ok = false;
    }
  }
  if (!ok) return false;
  std::string missing;
  for (int k = 1; k <= first.shard_count; ++k)
    if (!by_index.count(k))
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" +
                 std::to_string(first.shard_count);
  if (!missing.empty()) {
    std::fprintf(stderr,
                 "crazysim merge: %s %s of the suite %s missing: the merged report would lack "
                 "%s files\n",
                 missing.find(',') == std::string::npos ? "shard" : "shards", missing.c_str(),
                 missing.find(',') == std::string::npos ? "is" : "are",
                 missing.find(',') == std::string::npos ? "its" : "their");
    return false;
  }
  return true;
}

ExitCode merge(const MergeOptions& opt) {
  namespace rep = rt::report;
  const std::vector<ReportPath> reports = {{"--json", opt.json_path}, {"--junit", opt.junit_path}};
  const std::vector<std::string> problems = report_path_problems(reports);
  for (const auto& p : problems) std::fprintf(stderr, "crazysim merge: %s\n", p.c_str());
  if (!problems.empty()) return 2;
  std::FILE* const out = human_stream(reports);
  std::vector<rt::RunResult> runs;
  std::map<std::tuple<std::string, std::string, std::uint64_t>, std::string> seen;
  // The shards' manifests: which shard of how many, of which suite.
  std::vector<std::pair<std::string, rep::SuiteManifest>> manifests;
  std::vector<std::string> without_manifest;
  bool bad = false;
  for (const auto& path : opt.inputs) {
    std::string text, error;
    if (!rep::read_text_file(path, &text, &error)) {
      std::fprintf(stderr, "crazysim merge: %s\n", error.c_str());
      bad = true;
      continue;
    }
    rep::ParsedJsonReport parsed = rep::parse_json_report(text);
    if (!parsed.error.empty()) {
      std::fprintf(stderr, "crazysim merge: %s: %s\n", path.c_str(), parsed.error.c_str());
      bad = true;
      continue;
    }
    if (parsed.suite && parsed.suite->incomplete) {
      // A shard stopped by a signal lacks runs: merged, the suite would pass without them.
      std::fprintf(stderr,
                   "crazysim merge: %s is incomplete (shard %d/%d, stopped by %s): %zu run%s "
                   "not flown; run the shard again\n",
                   path.c_str(), parsed.suite->shard_index, parsed.suite->shard_count,
                   parsed.suite->interrupted_by.c_str(), parsed.suite->not_flown.size(),
                   parsed.suite->not_flown.size() == 1 ? "" : "s");
      bad = true;
    }
    if (parsed.suite)
      manifests.emplace_back(path, *parsed.suite);
    else
      without_manifest.push_back(path);
    for (auto& r : parsed.runs) {
      auto key = std::make_tuple(r.file, r.variant, r.seed);
      auto [it, fresh] = seen.emplace(key, path);
      if (!fresh) {
        std::fprintf(stderr, "crazysim merge: %s%s%s is in both %s and %s (overlapping shards?)\n",
                     r.file.c_str(), r.variant.empty() ? "" : " ", r.variant.c_str(),
                     it->second.c_str(), path.c_str());
        bad = true;
        continue;
      }
      runs.push_back(std::move(r));
    }
  }
  if (!bad && !covers_the_suite_once(manifests, without_manifest)) bad = true;
  if (bad) return 2;
  rep::sort_runs(runs);
  std::string error;
  if (!opt.json_path.empty() &&
      !write_report_text(opt.json_path,
                            manifests.empty()
                                ? rep::json_report(runs)
                                : [&] {
                                    rep::SuiteManifest whole;
                                    whole.inputs = manifests[0].second.inputs;
                                    whole.hashes = manifests[0].second.hashes;
                                    whole.split = manifests[0].second.split;
                                    whole.selection = manifests[0].second.selection;
                                    return rep::json_report(runs, &whole);
                                  }(),
                            &error)) {
    std::fprintf(stderr, "crazysim merge: %s\n", error.c_str());
    return 2;
  }
  if (!opt.junit_path.empty() &&
      !write_report_text(opt.junit_path, rep::junit_report(runs), &error)) {
    std::fprintf(stderr, "crazysim merge: %s\n", error.c_str());
    return 2;
  }
  rep::SuiteOutcome outcome = rep::suite_outcome(runs);
  outcome.allow_empty = opt.allow_empty;
  if (!opt.quiet) {
    std::fputs(rep::empty_runs_line(outcome, {}).c_str(), out);
    const std::string chosen = manifests.empty() || manifests[0].second.selection.empty()
                                   ? ""
                                   : " (runs chosen by " + manifests[0].second.selection + ")";
    std::fprintf(out, "merged %zu report%s%s: %s\n", opt.inputs.size(),
                 opt.inputs.size() == 1 ? "" : "s", chosen.c_str(),
                 rep::outcome_line(outcome).c_str());
  }
  return outcome.exit_code();
}

}  // namespace

void add_merge_command(CLI::App& app, Runner& run) {
  auto opt = std::make_shared<MergeOptions>();
  auto* cmd = app.add_subcommand("merge", "Join the JSON reports of a suite's shards into one");
  cmd->add_option("reports", opt->inputs, "JSON reports written by `crazysim check --json`")
      ->required();
  cmd->add_option("--json", opt->json_path, "Write the merged JSON report here ('-': stdout)");
  cmd->add_option("--junit", opt->junit_path,
                  "Write a JUnit XML report of the merged runs here ('-': stdout)");
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
  cmd->add_flag("--allow-empty", opt->allow_empty,
                "A run that judged nothing (no expectation, or none judged) does not exit 5");
  cmd->callback([&run, opt] { run = [opt] { return merge(*opt); }; });
}

}  // namespace crazysim::cli
