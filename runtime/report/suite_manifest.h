// What a report covers of its suite (the JSON report's "suite" and "incomplete", the HTML
// report's banner, the JUnit report's incomplete testsuite): shard K of N, the suite's whole
// input list with content hashes, how it was split and chosen, and whether a signal stopped
// it before every run was flown.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace crazysim::rt::report {

// What a report covers of its suite: shard K of N, and the suite's whole input list (every
// file of the suite, whichever shard flies it, by its shard key: its path relative to the
// suite's root folder), so that `merge` can refuse shards that do not cover the suite
// exactly once.
struct SuiteManifest {
  int shard_index = 1;
  int shard_count = 1;
  std::vector<std::string> inputs;  // sorted, each once
  // Per input, its content hash ("fnv1a64:..."; "" unreadable); empty in older reports.
  // merge refuses shards whose files differ (they changed between the shards' checkouts).
  std::vector<std::string> hashes;
  // How the shards were split: "" by hash of (file, variant), "durations fnv1a64:..." by a
  // timing file's times (that file's hash); merge wants the same in every shard.
  std::string split;
  // Which runs of the inputs the command line kept besides the shard ("" for all):
  // "--variant V", "-k 'EXPR'", "--last-failed fnv1a64:..." (that report's content hash);
  // merge wants the same in every shard.
  std::string selection;
  // A signal stopped the suite: the report holds only the runs that finished.
  bool incomplete = false;
  std::string interrupted_by;  // "SIGINT", "SIGTERM"
  struct Run {
    std::string file, variant;
    std::uint64_t seed = 0;
  };
  std::vector<Run> not_flown;  // this shard's runs the report lacks, in report order
};

}  // namespace crazysim::rt::report
