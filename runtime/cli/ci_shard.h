// `check --shard auto`: the shard a CI engine's own variables give, and the plain default
// when they are present and --shard is not given (the summary says so):
//   GitLab `parallel:`      CI_NODE_INDEX (1-based), CI_NODE_TOTAL
//   Bazel test sharding     TEST_SHARD_INDEX (0-based), TEST_TOTAL_SHARDS; and the file
//                           TEST_SHARD_STATUS_FILE names is touched (Bazel's "this test
//                           shards" acknowledgement)
//   Kubernetes Indexed Job  JOB_COMPLETION_INDEX (0-based); the total from `--shard auto/N`
//                           or CRAZYSIM_SHARD_TOTAL (Kubernetes gives none)
//   Slurm job array         SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT, and
//                           SLURM_ARRAY_TASK_MIN / SLURM_ARRAY_TASK_STEP (index =
//                           (ID - MIN) / STEP, so `--array=1-4` and `--array=0-6:2` work)
// looked for in that order (the first convention present wins). GitHub Actions has no such
// variables: a matrix passes --shard K/N (docs/verification.md).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "runtime/cli/suite_inputs.h"

namespace crazysim::cli {

// Reads a variable: none when unset.
using Environment = std::function<std::optional<std::string>(const char*)>;

// The process's environment.
Environment process_environment();

struct CiShard {
  Shard shard;
  std::string engine;       // "GitLab", "Bazel", "Kubernetes", "Slurm"
  std::string variables;    // "CI_NODE_INDEX=2 CI_NODE_TOTAL=4"
  std::string status_file;  // Bazel's TEST_SHARD_STATUS_FILE ("" when none)
};

// The shard the environment gives; `total` is N of `--shard auto/N` (Kubernetes). None when
// no convention is present (then `error` stays ""), or with a message in `error` when one
// is present but wrong (an index out of range, a total missing or not a number).
std::optional<CiShard> ci_shard(const Environment& env, std::optional<int> total,
                                std::string* error);

}  // namespace crazysim::cli
