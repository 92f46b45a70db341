// `crazysim check INPUTS...`: flies every run of a suite (files, directories, globs; each
// variant of a sweep is its own run) on -j worker threads in all, and judges them.
// Prints one line per run (in input order) with its verdict and time, the expectations
// of a failed run (of every run with -v), a progress bar on a TTY, then the statistical
// expectations judged over seed sweeps; writes JSON, JUnit and HTML reports and the
// artifacts of failing runs. Exit: 2 when any run has errors (or the inputs are wrong),
// else 1 when any run or statistical expectation fails, else 5 when any run judged nothing
// (no expectation, or none judged; unless --allow-empty), else 0; 3 on an internal error;
// 130 (SIGINT) or 143 (SIGTERM) when a signal stopped the suite: the reports are written
// all the same, with the runs that finished, marked incomplete (runtime/cli/interruption.h).
// Report paths are checked before anything flies; "-" writes that report to stdout, and
// the human text then goes to stderr.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dsl/frontend.h"
#include "runtime/apps/fleet_apps.h"
#include "runtime/cli/ci_shard.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/interruption.h"
#include "runtime/cli/last_failed.h"
#include "runtime/cli/progress_bar.h"
#include "runtime/cli/report_paths.h"
#include "runtime/cli/run_filter.h"
#include "runtime/cli/shard_durations.h"
#include "runtime/cli/suite_inputs.h"
#include "runtime/cli/validators.h"
#include "runtime/report/html_report.h"
#include "runtime/report/json_report.h"
#include "runtime/report/junit_report.h"
#include "runtime/report/run_order.h"
#include "runtime/report/seed_statistics.h"
#include "runtime/report/suite_outcome.h"
#include "runtime/report/telemetry_csv.h"
#include "runtime/report/terminal_text.h"
#include "runtime/sim/simulation.h"

namespace crazysim::cli {
namespace {

struct CheckArgs {
  std::vector<std::string> inputs;
  int threads = 0;
  double timeout_s = 0;
  std::string shard;
  std::string variant;
  std::optional<std::uint64_t> seed;
  std::string json_path, junit_path, report_path, artifacts_dir;
  bool verbose = false;
  bool quiet = false;
  bool syntax_only = false;  // load and judge the language only, fly nothing
  bool allow_empty = false;  // a run that judges nothing does not make the exit code 5
  bool list = false;         // print the runs it would fly, fly nothing
  std::string keyword;       // -k: pytest's expression over file, variant, title
  std::string last_failed;   // a previous JSON report: fly again what did not pass
  std::string durations;     // timing file: written (no --shard), or read to balance shards
};

// Which runs the command line keeps besides the shard: --variant, -k, --last-failed.
struct Selection {
  std::optional<RunFilter> keyword;
  std::optional<LastFailed> last_failed;
  // What a report says about it ("" for every run): "-k 'x' --last-failed fnv1a64:...".
  std::string text;
  std::size_t kept = 0;  // runs of the whole suite (every shard) -k kept
};

// One run of the suite: a scenario to fly, or a file that did not load.
struct Job {
  std::string file;
  std::string key;                        // its file's shard key
  std::optional<dsl::Scenario> scenario;  // none: `result` already holds the load error
  rt::RunResult result;
  bool done = false;
  bool flown = false;      // its diagnostics come from flying, not from loading
  bool abandoned = false;  // a signal stopped the suite before this run finished
};

// A file name for a run's artifacts: its path and variant with anything unusual replaced.
std::string artifact_stem(const rt::RunResult& r) {
  std::string s = r.file;
  if (s.size() > 4 && s.compare(s.size() - 4, 4, ".scn") == 0) s.resize(s.size() - 4);
  while (s.rfind("./", 0) == 0) s.erase(0, 2);
  if (!r.variant.empty()) s += "__" + r.variant;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
          c == '='))
      c = '_';
  return s;
}

bool is_tty(std::FILE* f) { return isatty(fileno(f)) == 1; }

bool color_wanted(std::FILE* f) {
  const char* no_color = std::getenv("NO_COLOR");
  return (no_color == nullptr || *no_color == '\0') && is_tty(f);
}

// Loads every input file and turns it into jobs: one per variant in the shard (and of the
// chosen variant); a file with errors is one job (its errors are shown once, by the shard
// that owns (file, "")).
// With a timing file (--shard K/N --durations FILE), shards are balanced by file instead
// of hashed by run. `shard_keys` and `hashes` get the suite's inputs, for the manifest.
bool collect_jobs(const CheckArgs& args, const Shard& shard, const std::optional<Durations>& times,
                  Selection& selection, std::FILE* out, std::vector<Job>& jobs,
                  std::vector<rt::report::SyntaxCheck>& syntax,
                  std::vector<std::string>& shard_keys, std::vector<std::string>& hashes) {
  ExpandedInputs inputs = expand_inputs(args.inputs);
  bool ok = inputs.errors.empty();
  for (const auto& e : inputs.errors) std::fprintf(stderr, "crazysim check: %s\n", e.c_str());
  std::map<std::string, std::string> hash_of;
  for (std::size_t f = 0; f < inputs.files.size(); ++f)
    hash_of.emplace(inputs.keys[f], content_hash(inputs.files[f]));
  shard_keys.clear();
  hashes.clear();
  for (const auto& [key, hash] : hash_of) {
    shard_keys.push_back(key);
    hashes.push_back(hash);
  }
  std::map<std::string, int> balanced;
  if (times && shard.count > 1) balanced = balanced_shards(shard_keys, *times, shard.count);
  auto owns = [&](const std::string& key, const std::string& variant) {
    if (!balanced.empty()) return balanced.at(key) == shard.index;  // the whole file
    return in_shard(shard, key, variant);
  };
  bool variant_seen = false;
  for (std::size_t f = 0; f < inputs.files.size(); ++f) {
    const std::string& file = inputs.files[f];
    const std::string& key = inputs.keys[f];  // shards split by it, not by the spelling
    dsl::LoadResult loaded = dsl::load_scenario_file(file);
    const bool owns_file = owns(key, "");
    if (owns_file)
      for (const auto& d : loaded.diagnostics)
        std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
    if (args.syntax_only) {
      if (!owns_file) continue;
      rt::report::SyntaxCheck checked;
      checked.file = file;
      checked.ok = loaded.ok();
      checked.variants = loaded.ok() ? static_cast<int>(loaded.variants.size()) : 0;
      checked.diagnostics = loaded.diagnostics;
      syntax.push_back(std::move(checked));
      if (loaded.ok())
        std::fprintf(out, "%s: OK (syntax; %zu variant%s)\n", file.c_str(), loaded.variants.size(),
                     loaded.variants.size() == 1 ? "" : "s");
      else
        std::fprintf(out, "%s: ERROR (the scenario has errors)\n", file.c_str());
      ok = ok && loaded.ok();
      continue;
    }
    // -k and --last-failed, before the shard: every shard sees the same runs wanted.
    auto selected = [&](const std::string& variant, const std::string& title) {
      bool keep = true;
      if (selection.last_failed) keep = selection.last_failed->wants(file, variant);
      if (keep && selection.keyword) {
        keep = selection.keyword->matches(RunNames{{file, key, variant, title}});
        selection.kept += keep;
      }
      return keep;
    };
    if (!loaded.ok()) {
      if (!selected("", "")) continue;
      if (!owns_file || !args.variant.empty()) continue;
      Job job;
      job.file = file;
      job.key = key;
      job.result.file = file;
      job.result.verdict = rt::Verdict::Error;
      job.result.diagnostics = loaded.diagnostics;
      job.done = true;
      jobs.push_back(std::move(job));
      continue;
    }
    // A file with statistical expectations keeps each seed group on one shard, so that every
    // shard's report judges them over all their seeds (see docs/scenario-language.md).
    bool statistical = false;
    for (const auto& scenario : loaded.variants)
      for (const auto& e : scenario.expectations) statistical = statistical || e.seed_share;
    for (auto& scenario : loaded.variants) {
      if (!args.variant.empty() && scenario.variant != args.variant) continue;
      variant_seen = true;
      if (!selected(scenario.variant, scenario.title)) continue;
      const std::string shard_key =
          statistical ? rt::report::seed_group(scenario.variant) : scenario.variant;
      if (!owns(key, shard_key)) continue;
      if (args.seed) scenario.seed = *args.seed;
      scenario.file = file;
      Job job;
      job.file = file;
      job.key = key;
      job.scenario = std::move(scenario);
      jobs.push_back(std::move(job));
    }
  }
  if (!args.variant.empty() && !variant_seen && !args.syntax_only) {
    std::fprintf(stderr, "crazysim check: no run has the variant '%s'\n", args.variant.c_str());
    ok = false;
  }
  if (selection.last_failed && ok) {
    // A failed run the inputs no longer have would make the rerun pass without it.
    const std::vector<std::string> lost = selection.last_failed->unmatched();
    for (const auto& l : lost)
      std::fprintf(stderr, "crazysim check: --last-failed %s: %s is not among the inputs\n",
                   args.last_failed.c_str(), l.c_str());
    ok = lost.empty();
  }
  return ok;
}

// The largest separation threshold among the scenario's comparisons, for the report's plot.
void largest_separation_threshold(const dsl::Formula& p, std::optional<double>& out) {
  if (p.kind == dsl::Formula::Kind::Compare && p.signal.kind == dsl::SignalKind::Separation &&
      (p.op == dsl::CompareOp::Greater || p.op == dsl::CompareOp::GreaterEqual))
    out = out ? std::max(*out, p.threshold) : p.threshold;
  for (const auto& c : p.children)
    if (c) largest_separation_threshold(*c, out);
}

rt::RunResult internal_error_result(const dsl::Scenario& s, const std::string& what) {
  rt::RunResult r;
  r.file = s.file;
  r.title = s.title;
  r.variant = s.variant;
  r.seed = s.seed;
  r.verdict = rt::Verdict::Error;
  r.drones = static_cast<int>(s.drones.size());
  dsl::Diagnostic d;
  d.file = s.file;
  d.message = "internal error: " + what;
  r.diagnostics.push_back(d);
  return r;
}

bool write_report(const std::string& path, const std::string& text) {
  std::string error;
  if (write_report_text(path, text, &error)) return true;
  std::fprintf(stderr, "crazysim check: %s\n", error.c_str());
  return false;
}

// The shard: --shard K/N; --shard auto (or auto/N) from a CI engine's variables, which are
// also the default without --shard (runtime/cli/ci_shard.h). `note` says where an automatic
// one came from. False (after saying why) when the shard cannot be known.
bool choose_shard(const std::string& option, Shard& shard, std::string& note) {
  const bool automatic = option == "auto" || option.rfind("auto/", 0) == 0;
  if (!option.empty() && !automatic) {
    auto parsed = parse_shard(option);
    if (!parsed) {
      std::fprintf(stderr,
                   "crazysim check: --shard wants K/N with 1 <= K <= N, auto or auto/N, not "
                   "'%s'\n",
                   option.c_str());
      return false;
    }
    shard = *parsed;
    return true;
  }
  std::optional<int> total;
  if (option.rfind("auto/", 0) == 0) {
    auto n = parse_shard("1/" + option.substr(5));
    if (!n) {
      std::fprintf(stderr, "crazysim check: --shard auto/N wants N >= 1, not '%s'\n",
                   option.c_str());
      return false;
    }
    total = n->count;
  }
  std::string error;
  std::optional<CiShard> ci = ci_shard(process_environment(), total, &error);
  if (!ci && error.empty()) {
    if (!automatic) return true;  // no CI engine's variables: the whole suite
    std::fprintf(stderr,
                 "crazysim check: --shard %s: no CI engine's shard variables (GitLab's "
                 "CI_NODE_INDEX/CI_NODE_TOTAL, Bazel's TEST_SHARD_INDEX/TEST_TOTAL_SHARDS, "
                 "Kubernetes' JOB_COMPLETION_INDEX, Slurm's SLURM_ARRAY_TASK_ID/"
                 "SLURM_ARRAY_TASK_COUNT)\n",
                 option.c_str());
    return false;
  }
  if (!ci && !automatic && error.rfind("Kubernetes: JOB_COMPLETION_INDEX gives no total", 0) == 0) {
    // An Indexed Job's pods may run anything: without a total this is no shard of a suite.
    std::fprintf(stderr, "crazysim check: not sharding: %s\n", error.c_str());
    return true;
  }
  if (!ci) {
    std::fprintf(stderr, "crazysim check: %s%s\n", automatic ? "--shard auto: " : "",
                 error.c_str());
    return false;
  }
  shard = ci->shard;
  note = "shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + " from " +
         ci->engine + " (" + ci->variables + ")";
  if (!ci->status_file.empty()) {
    // Bazel's acknowledgement that the test shards: the file exists, freshly modified.
    std::FILE* f = std::fopen(ci->status_file.c_str(), "a");
    if (!f || std::fclose(f) != 0) {
      std::fprintf(stderr, "crazysim check: cannot touch TEST_SHARD_STATUS_FILE %s\n",
                   ci->status_file.c_str());
      return false;
    }
    utimensat(AT_FDCWD, ci->status_file.c_str(), nullptr, 0);
  }
  return true;
}

int check(const CheckArgs& args) {
  const auto started = std::chrono::steady_clock::now();
  Shard shard;
  std::string shard_note;  // an automatic shard: where it came from
  if (!choose_shard(args.shard, shard, shard_note)) return 2;
  // Before anything flies: a report that cannot be written fails now, not after the suite.
  const bool write_durations = !args.durations.empty() && shard.count <= 1;
  const std::vector<ReportPath> reports = {{"--json", args.json_path},
                                           {"--junit", args.junit_path},
                                           {"--report", args.report_path},
                                           {"--durations", write_durations ? args.durations : ""}};
  const std::vector<std::string> problems = report_path_problems(reports);
  for (const auto& p : problems) std::fprintf(stderr, "crazysim check: %s\n", p.c_str());
  if (!problems.empty()) return 2;
  std::FILE* const out = human_stream(reports);  // stdout, unless a report goes there
  if (!shard_note.empty()) std::fprintf(out, "crazysim check: %s\n", shard_note.c_str());

  Selection selection;
  if (!args.keyword.empty()) {
    std::string error;
    selection.keyword = RunFilter::parse(args.keyword, &error);
    if (!selection.keyword) {
      std::fprintf(stderr, "crazysim check: %s\n", error.c_str());
      return 2;
    }
    selection.text = "-k '" + args.keyword + "'";
  }
  if (!args.last_failed.empty()) {
    std::string error;
    selection.last_failed = LastFailed::read(args.last_failed, &error);
    if (!selection.last_failed) {
      std::fprintf(stderr, "crazysim check: %s\n", error.c_str());
      return 2;
    }
    // By its content, not its path: the same on every runner, whatever its checkout.
    selection.text += (selection.text.empty() ? "" : " ") + std::string("--last-failed ") +
                      content_hash(args.last_failed);
    if (selection.last_failed->size() == 0)
      std::fprintf(out, "--last-failed %s: every run passed, nothing to fly again\n",
                   args.last_failed.c_str());
  }
  if (!args.variant.empty())
    selection.text =
        "--variant " + args.variant + (selection.text.empty() ? "" : " ") + selection.text;

  // --shard K/N --durations FILE: balanced by the timing file's times.
  std::optional<Durations> timing;
  std::string split;
  if (!args.durations.empty() && !write_durations) {
    std::string text, error;
    if (!rt::report::read_text_file(args.durations, &text, &error) ||
        !(timing = parse_durations(text, &error))) {
      std::fprintf(stderr, "crazysim check: --durations %s: %s\n", args.durations.c_str(),
                   error.c_str());
      return 2;
    }
    split = "durations " + content_hash(args.durations);
  }

  std::vector<Job> jobs;
  std::vector<rt::report::SyntaxCheck> syntax;
  std::vector<std::string> shard_keys, hashes;
  bool inputs_ok =
      collect_jobs(args, shard, timing, selection, out, jobs, syntax, shard_keys, hashes);
  if (selection.keyword && selection.kept == 0 && inputs_ok) {
    // A -k that matches nothing is a typo more often than a choice: as pytest, exit 5.
    std::fprintf(stderr, "crazysim check: -k '%s' matches no run of the suite%s\n",
                 args.keyword.c_str(), args.allow_empty ? "" : " (exit 5 unless --allow-empty)");
    if (!args.allow_empty) return rt::report::SuiteOutcome::kExitEmpty;
  }
  if (args.list) {
    // The runs it would fly, one a line, in the order it would fly them; nothing flies.
    bool loaded = true;  // a file with errors would make check exit 2: so does its list
    for (const auto& j : jobs) {
      if (!j.scenario) {
        std::fprintf(out, "%s (has errors: not flown)\n", j.file.c_str());
        loaded = false;
        continue;
      }
      const dsl::Scenario& sc = *j.scenario;
      std::fprintf(out, "%s%s%s%s seed %llu\n", j.file.c_str(), sc.variant.empty() ? "" : " [",
                   sc.variant.c_str(), sc.variant.empty() ? "" : "]",
                   static_cast<unsigned long long>(sc.seed));
    }
    std::fflush(out);
    return inputs_ok && loaded ? 0 : 2;
  }
  if (args.syntax_only) {
    // The lint alone, for editors and CI: per file, its verdict and diagnostics.
    if (!args.json_path.empty() &&
        !write_report(args.json_path, rt::report::syntax_json_report(syntax)))
      return 2;
    return inputs_ok ? 0 : 2;
  }

  const int threads = args.threads > 0
                          ? args.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::size_t to_fly = 0;
  double total_sim_s = 0;
  for (const auto& j : jobs)
    if (j.scenario) {
      ++to_fly;
      total_sim_s += dsl::time_to_seconds(j.scenario->duration);
    }
  // -j is the number of threads in all: runs in parallel first, the rest to each
  // run's fleet partitions.
  const int concurrent =
      static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(threads, to_fly)));
  const int per_run = std::max(1, threads / concurrent);
  const bool keep_traces = !args.report_path.empty() || !args.artifacts_dir.empty();

  rt::report::TerminalStyle style;
  style.color = color_wanted(out);
  style.verbose = args.verbose;
  std::unique_ptr<ProgressBar> bar;
  if (!args.quiet && is_tty(stderr) && out != stderr && to_fly > 0)
    bar = std::make_unique<ProgressBar>(stderr, static_cast<int>(to_fly), total_sim_s);

  // SIGINT/SIGTERM from here on: no run starts, the running ones stop, the reports say so.
  InterruptGuard interrupt;
  const std::atomic<bool>& stop = InterruptGuard::stop_flag();

  std::mutex mutex;
  std::condition_variable cv;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> internal{false};
  auto worker = [&] {
    for (;;) {
      std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      Job& job = jobs[i];
      if (!job.scenario) continue;
      if (stop) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          job.abandoned = true;
          job.done = true;
        }
        cv.notify_all();
        continue;
      }
      rt::RunResult result;
      try {
        rt::RunOptions opts;
        opts.threads = per_run;
        opts.timeout_s = args.timeout_s;
        opts.cancel = &stop;
        double flown = 0;
        if (bar)
          opts.progress = [&bar, &flown](double sim_s, double) {
            bar->advance(sim_s - flown);
            flown = sim_s;
          };
        result = rt::run_scenario(*job.scenario, opts);
        if (!result.separation_threshold_m)
          for (const auto& e : job.scenario->expectations)
            if (e.formula) largest_separation_threshold(*e.formula, result.separation_threshold_m);
        if (bar) bar->advance(std::max(0.0, result.sim_time_s - flown));
      } catch (const rt::apps::AppFault& e) {
        // The app's code crashed or ran away: the run ends in an error at its `app` line.
        result = internal_error_result(*job.scenario, e.what());
        result.diagnostics.back().message = std::string("app fault: ") + e.what();
        result.diagnostics.back().file = e.app.file;
        result.diagnostics.back().where = e.app.where;
        internal = true;
      } catch (const std::exception& e) {
        result = internal_error_result(*job.scenario, e.what());
        internal = true;
      } catch (...) {
        result = internal_error_result(*job.scenario, "unknown exception");
        internal = true;
      }
      if (!keep_traces) {
        result.traces.clear();
        result.separation_trace.clear();
        for (auto& e : result.expectations) e.margin_trace.clear();
      }
      if (bar) bar->run_done();
      {
        std::lock_guard<std::mutex> lock(mutex);
        // Stopped while it flew (it ended early): not a result, never a false pass.
        if (stop && result.sim_time_s < dsl::time_to_seconds(job.scenario->duration)) {
          job.abandoned = true;
        } else {
          job.result = std::move(result);
          job.scenario.reset();
          job.flown = true;
        }
        job.done = true;
      }
      cv.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < concurrent && to_fly > 0; ++t) pool.emplace_back(worker);

  // Lines in input order, each as soon as its run and all before it are done.
  double sim_s = 0, runs_s = 0;
  for (auto& job : jobs) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      cv.wait(lock, [&job] { return job.done; });
    }
    if (job.abandoned) continue;
    const rt::RunResult& r = job.result;
    sim_s += r.sim_time_s;
    runs_s += r.timing.wall_s;
    if (bar) bar->clear();
    bool quiet_pass =
        args.quiet && (r.verdict == rt::Verdict::Pass || r.verdict == rt::Verdict::XFail);
    if (!quiet_pass) {
      std::fputs(rt::report::run_line(r, style).c_str(), out);
      std::fputs(rt::report::detail_lines(r, style).c_str(), out);
      std::fflush(out);
    }
    if (job.flown)
      for (const auto& d : r.diagnostics) std::fputs(dsl::format_diagnostic(d).c_str(), stderr);
  }
  for (auto& t : pool) t.join();
  if (bar) bar->clear();

  // Per file, its runs' wall time: what --shard K/N --durations balances by.
  Durations took;
  for (const auto& j : jobs)
    if (j.flown) took[j.key] += j.result.timing.wall_s;
  rt::report::SuiteManifest manifest;
  manifest.shard_index = shard.index;
  manifest.shard_count = shard.count;
  manifest.inputs = shard_keys;
  manifest.hashes = hashes;
  manifest.split = split;
  manifest.selection = selection.text;
  std::vector<rt::RunResult> results;
  results.reserve(jobs.size());
  for (auto& j : jobs) {
    if (!j.abandoned) {
      results.push_back(std::move(j.result));
      continue;
    }
    manifest.not_flown.push_back({j.scenario->file, j.scenario->variant, j.scenario->seed});
  }
  const int signo = InterruptGuard::signal_number();
  if (signo != 0) {
    manifest.incomplete = true;
    manifest.interrupted_by = signal_name(signo);
    std::sort(manifest.not_flown.begin(), manifest.not_flown.end(),
              [](const rt::report::SuiteManifest::Run& a, const rt::report::SuiteManifest::Run& b) {
                if (a.file != b.file) return a.file < b.file;
                if (int c = rt::report::natural_compare(a.variant, b.variant)) return c < 0;
                return a.seed < b.seed;
              });
    std::fprintf(stderr,
                 "crazysim check: stopped by %s: %zu run%s not flown; writing the reports of "
                 "the %zu that finished, marked incomplete\n",
                 manifest.interrupted_by.c_str(), manifest.not_flown.size(),
                 manifest.not_flown.size() == 1 ? "" : "s", results.size());
  }
  bool written = true;
  if (!args.json_path.empty())
    written &= write_report(args.json_path, rt::report::json_report(results, &manifest));
  if (!args.junit_path.empty())
    written &= write_report(args.junit_path, rt::report::junit_report(results, &manifest));
  if (!args.report_path.empty())
    written &= write_report(args.report_path, rt::report::html_report(results, {}, &manifest));
  if (write_durations && signo == 0) written &= write_report(args.durations, durations_json(took));
  if (!args.artifacts_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.artifacts_dir, ec);
    for (const auto& r : results) {
      if (r.verdict != rt::Verdict::Fail && r.verdict != rt::Verdict::Error) continue;
      std::string stem = args.artifacts_dir + "/" + artifact_stem(r);
      written &= write_report(stem + ".html", rt::report::html_report({r}));
      if (!r.traces.empty()) written &= write_report(stem + ".csv", rt::report::traces_csv(r));
    }
  }
  std::vector<rt::report::SeedStatistic> stats = rt::report::seed_statistics(results);
  if (args.quiet)
    stats.erase(std::remove_if(stats.begin(), stats.end(),
                               [](const rt::report::SeedStatistic& st) {
                                 return st.verdict != rt::Verdict::Fail;
                               }),
                stats.end());
  std::fputs(rt::report::statistics_lines(stats, style).c_str(), out);
  rt::report::SuiteOutcome outcome = rt::report::suite_outcome(results);
  outcome.other_error = !inputs_ok || !written;  // the summary must not say PASS then exit 2
  outcome.allow_empty = args.allow_empty;
  outcome.interrupted_by = manifest.interrupted_by;
  outcome.shard_note = shard_note;
  outcome.not_flown = static_cast<int>(manifest.not_flown.size());
  rt::report::SuiteTimes times;
  times.sim_s = sim_s;
  times.runs_s = runs_s;
  times.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fputs(rt::report::empty_runs_line(outcome, style).c_str(), out);
  std::fputs(rt::report::summary_line(outcome, times, style).c_str(), out);
  std::fflush(out);
  if (signo != 0) return interrupted_exit_code(signo);
  if (internal) return 3;
  return outcome.exit_code();
}

}  // namespace

void add_check_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand("check", "Fly scenarios and judge their expectations");
  cmd->add_option("inputs", args->inputs, "Scenario files, directories (every .scn below) or globs")
      ->required();
  cmd->add_option("-j,--jobs", args->threads,
                  "Worker threads in all, over runs and fleet partitions (default: cores)");
  cmd->add_option("--timeout", args->timeout_s,
                  "Wall-time limit per run, s (a run past it is an error; default: none)")
      ->check(positive_number());
  cmd->add_option("--shard", args->shard,
                  "Run only shard K of N (K/N), stable under reordering; auto (or auto/N): from "
                  "GitLab, Bazel, Kubernetes or Slurm variables, the default when they are set");
  cmd->add_option("--variant", args->variant,
                  "Run only the variant of this name (e.g. latency=20ms)");
  cmd->add_option("--seed", args->seed, "Override every run's seed");
  cmd->add_option("--json", args->json_path,
                  "Write the JSON report (schema 1) here ('-': stdout, the summary to stderr)");
  cmd->add_option("--junit", args->junit_path,
                  "Write a JUnit XML report here ('-': stdout, the summary to stderr)");
  cmd->add_option("--report", args->report_path,
                  "Write the HTML report (one self-contained file) here ('-': stdout)");
  cmd->add_option("--artifacts", args->artifacts_dir,
                  "Keep telemetry CSV and HTML of failing runs here");
  cmd->add_flag("-v,--verbose", args->verbose, "Show the expectations of every run");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar, no lines for passing runs");
  cmd->add_flag("--syntax", args->syntax_only,
                "Only check the files (language and units; params and apps are checked in flight); "
                "with --json, a lint report");
  cmd->add_flag("--allow-empty", args->allow_empty,
                "A run that judges nothing (no expectation, or none judged) does not exit 5");
  cmd->add_flag("--list", args->list,
                "Print the runs it would fly (file [variant] seed N), one a line; fly nothing");
  cmd->add_option("-k", args->keyword,
                  "Only runs matching this expression (as pytest's -k): words matched in the "
                  "file, variant or title, with not, and, or, parentheses");
  cmd->add_option("--durations", args->durations,
                  "Timing file: without --shard, write each file's run time here; with "
                  "--shard K/N, balance the shards by its times (longest first)");
  cmd->add_option("--last-failed", args->last_failed,
                  "Only the runs this JSON report did not pass (failed, errors, not flown)");
  cmd->callback([&run, args] { run = [args] { return check(*args); }; });
}

}  // namespace crazysim::cli
