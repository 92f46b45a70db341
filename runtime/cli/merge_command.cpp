// `crazysim merge A.json B.json ... [--json ALL.json] [--junit ALL.xml]`: joins the JSON
// reports of the shards of a suite into one, in report order, exactly as one unsharded
// run would have written it (timing aside). A run found in two reports (overlapping
// shards) is an error. The statistical expectations over seed sweeps are recomputed from
// the merged runs (`check --shard` keeps each seed group on one shard, so each shard's
// report judges them too, and the merged report says the same). Exit code: 2 on unreadable or
// overlapping input, else that of the merged runs, as `check` gives it (2 any error, 1 any
// fail, statistical ones too, 5 any run that judged nothing unless --allow-empty, 0).
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "runtime/cli/commands.h"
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

ExitCode merge(const MergeOptions& opt) {
  namespace rep = rt::report;
  std::vector<rt::RunResult> runs;
  std::map<std::tuple<std::string, std::string, std::uint64_t>, std::string> seen;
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
  if (bad) return 2;
  rep::sort_runs(runs);
  std::string error;
  if (!opt.json_path.empty() &&
      !rep::write_text_file(opt.json_path, rep::json_report(runs), &error)) {
    std::fprintf(stderr, "crazysim merge: %s\n", error.c_str());
    return 2;
  }
  if (!opt.junit_path.empty() &&
      !rep::write_text_file(opt.junit_path, rep::junit_report(runs), &error)) {
    std::fprintf(stderr, "crazysim merge: %s\n", error.c_str());
    return 2;
  }
  rep::SuiteOutcome outcome = rep::suite_outcome(runs);
  outcome.allow_empty = opt.allow_empty;
  if (!opt.quiet) {
    std::fputs(rep::empty_runs_line(outcome, {}).c_str(), stdout);
    std::printf("merged %zu report%s: %s\n", opt.inputs.size(), opt.inputs.size() == 1 ? "" : "s",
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
  cmd->add_option("--json", opt->json_path, "Write the merged JSON report here");
  cmd->add_option("--junit", opt->junit_path, "Write a JUnit XML report of the merged runs here");
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
  cmd->add_flag("--allow-empty", opt->allow_empty,
                "A run that judged nothing (no expectation, or none judged) does not exit 5");
  cmd->callback([&run, opt] { run = [opt] { return merge(*opt); }; });
}

}  // namespace crazysim::cli
