#include "runtime/cli/ci_shard.h"

#include <algorithm>
#include <cstdlib>

namespace crazysim::cli {
namespace {

std::optional<long> number(const std::string& s) {
  if (s.empty() || s.size() > 9 ||
      !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::strtol(s.c_str(), nullptr, 10);
}

// Reads the named variables of one convention; fills `error` when one is not a number.
struct Reader {
  const Environment& env;
  std::string engine;
  std::string variables;
  std::string* error;

  std::optional<std::string> raw(const char* name) {
    auto v = env(name);
    if (v) variables += (variables.empty() ? "" : " ") + std::string(name) + "=" + *v;
    return v;
  }
  std::optional<long> get(const char* name) {
    auto v = raw(name);
    if (!v) return std::nullopt;
    auto n = number(*v);
    if (!n && error->empty()) *error = engine + ": " + name + "='" + *v + "' is not a count";
    return n;
  }
};

// K/N from a 0-based or 1-based index, or an error naming the variables.
std::optional<CiShard> make(Reader& r, long index0, long total, const std::string& status = "") {
  if (!r.error->empty()) return std::nullopt;
  if (total < 1 || index0 < 0 || index0 >= total) {
    *r.error = r.engine + ": " + r.variables + " is not a shard of " + std::to_string(total);
    return std::nullopt;
  }
  CiShard s;
  s.shard = Shard{static_cast<int>(index0 + 1), static_cast<int>(total)};
  s.engine = r.engine;
  s.variables = r.variables;
  s.status_file = status;
  return s;
}

}  // namespace

Environment process_environment() {
  return [](const char* name) -> std::optional<std::string> {
    const char* v = std::getenv(name);
    if (v == nullptr || *v == '\0') return std::nullopt;
    return std::string(v);
  };
}

std::optional<CiShard> ci_shard(const Environment& env, std::optional<int> total,
                                std::string* error) {
  error->clear();
  if (env("CI_NODE_INDEX") || env("CI_NODE_TOTAL")) {
    Reader r{env, "GitLab", "", error};
    auto k = r.get("CI_NODE_INDEX"), n = r.get("CI_NODE_TOTAL");
    if (!k || !n) {
      if (error->empty()) *error = "GitLab: CI_NODE_INDEX and CI_NODE_TOTAL go together";
      return std::nullopt;
    }
    return make(r, *k - 1, *n);
  }
  if (env("TEST_SHARD_INDEX") || env("TEST_TOTAL_SHARDS")) {
    Reader r{env, "Bazel", "", error};
    auto k = r.get("TEST_SHARD_INDEX"), n = r.get("TEST_TOTAL_SHARDS");
    if (!k || !n) {
      if (error->empty()) *error = "Bazel: TEST_SHARD_INDEX and TEST_TOTAL_SHARDS go together";
      return std::nullopt;
    }
    return make(r, *k, *n, env("TEST_SHARD_STATUS_FILE").value_or(""));
  }
  if (env("JOB_COMPLETION_INDEX")) {
    Reader r{env, "Kubernetes", "", error};
    auto k = r.get("JOB_COMPLETION_INDEX");
    std::optional<long> n;
    if (total)
      n = *total;
    else
      n = r.get("CRAZYSIM_SHARD_TOTAL");
    if (!k || !n) {
      if (error->empty())
        *error =
            "Kubernetes: JOB_COMPLETION_INDEX gives no total: --shard auto/N or "
            "CRAZYSIM_SHARD_TOTAL=N (the Job's completions)";
      return std::nullopt;
    }
    return make(r, *k, *n);
  }
  if (env("SLURM_ARRAY_TASK_ID")) {
    Reader r{env, "Slurm", "", error};
    auto id = r.get("SLURM_ARRAY_TASK_ID"), n = r.get("SLURM_ARRAY_TASK_COUNT");
    auto min = r.get("SLURM_ARRAY_TASK_MIN"), step = r.get("SLURM_ARRAY_TASK_STEP");
    if (!id || !n) {
      if (error->empty()) *error = "Slurm: SLURM_ARRAY_TASK_ID needs SLURM_ARRAY_TASK_COUNT";
      return std::nullopt;
    }
    const long first = min.value_or(0), stride = std::max(1L, step.value_or(1));
    if ((*id - first) % stride != 0) {
      if (error->empty()) *error = "Slurm: " + r.variables + " is not a task of the array";
      return std::nullopt;
    }
    return make(r, (*id - first) / stride, *n);
  }
  return std::nullopt;
}

}  // namespace crazysim::cli
