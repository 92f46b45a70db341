// libFuzzer target over the JSON readers of `crazysim merge` and `check --shard
// --durations`: a report (runtime/report/json_report.h) and a timing file
// (runtime/cli/shard_durations.h). Any bytes in, an error message or a value out, never a
// crash or a sanitizer report; what parses is written again as merge writes it (JSON and
// JUnit), and that text must parse and write back to itself, byte for byte: a merge of
// merged reports changes nothing.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "runtime/cli/shard_durations.h"
#include "runtime/report/json_report.h"
#include "runtime/report/junit_report.h"
#include "runtime/report/run_order.h"
#include "runtime/report/suite_outcome.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_json_readers: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void report(const std::string& text) {
  namespace rep = crazysim::rt::report;
  rep::ParsedJsonReport parsed = rep::parse_json_report(text);
  if (!parsed.error.empty()) {
    if (!parsed.runs.empty()) fail("an error with runs", parsed.error);
    return;
  }
  rep::sort_runs(parsed.runs);
  const rep::SuiteManifest* suite = parsed.suite ? &*parsed.suite : nullptr;
  const std::string once = rep::json_report(parsed.runs, suite);
  rep::ParsedJsonReport again = rep::parse_json_report(once);
  if (!again.error.empty()) fail("a written report does not parse", again.error + "\n" + once);
  if (again.runs.size() != parsed.runs.size()) fail("runs lost in a round trip", once);
  const std::string twice = rep::json_report(again.runs, again.suite ? &*again.suite : nullptr);
  if (twice != once) fail("a report written twice differs", once + "\n----\n" + twice);
  (void)rep::junit_report(parsed.runs, suite);
  const rep::SuiteOutcome outcome = rep::suite_outcome(parsed.runs);
  (void)rep::outcome_line(outcome);
  (void)outcome.exit_code();
}

void durations(const std::string& text) {
  namespace cli = crazysim::cli;
  std::string error;
  const auto d = cli::parse_durations(text, &error);
  if (!d) {
    if (error.empty()) fail("a timing file refused without a message", text);
    return;
  }
  const std::string once = cli::durations_json(*d);
  std::string error2;
  const auto again = cli::parse_durations(once, &error2);
  if (!again) fail("a written timing file does not parse", error2 + "\n" + once);
  if (cli::durations_json(*again) != once) fail("a timing file written twice differs", once);
  // balanced_shards takes the suite's keys sorted, each once: the file's and one it lacks.
  std::set<std::string> key_set{"zz/not_in_the_file.scn"};
  for (const auto& [k, v] : *d) key_set.insert(k);
  const std::vector<std::string> keys(key_set.begin(), key_set.end());
  for (int count = 1; count <= 3; ++count) {
    const auto shards = cli::balanced_shards(keys, *d, count);
    if (shards.size() != keys.size()) fail("a key without a shard", once);
    for (const auto& [k, s] : shards) {
      if (s < 1 || s > count) fail("a shard out of range", k);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  report(text);
  durations(text);
  return 0;
}
