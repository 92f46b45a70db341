#include "runtime/cli/ci_shard.h"

#include <gtest/gtest.h>

#include <map>

namespace crazysim::cli {
namespace {

Environment env(std::map<std::string, std::string> vars) {
  return [vars](const char* name) -> std::optional<std::string> {
    auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

std::string shard_of(std::map<std::string, std::string> vars, std::optional<int> total = {}) {
  std::string error;
  auto s = ci_shard(env(std::move(vars)), total, &error);
  if (!s) return error.empty() ? "none" : "error: " + error;
  return std::to_string(s->shard.index) + "/" + std::to_string(s->shard.count) + " " + s->engine;
}

TEST(CiShard, EachConventionsIndexBase) {
  EXPECT_EQ(shard_of({}), "none");
  EXPECT_EQ(shard_of({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "4"}}), "1/4 GitLab");
  EXPECT_EQ(shard_of({{"TEST_SHARD_INDEX", "0"}, {"TEST_TOTAL_SHARDS", "4"}}), "1/4 Bazel");
  EXPECT_EQ(shard_of({{"JOB_COMPLETION_INDEX", "3"}}, 4), "4/4 Kubernetes");
  EXPECT_EQ(shard_of({{"JOB_COMPLETION_INDEX", "3"}, {"CRAZYSIM_SHARD_TOTAL", "5"}}),
            "4/5 Kubernetes");
  EXPECT_EQ(shard_of({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}), "1/4 Slurm");
}

TEST(CiShard, SlurmArraysMayStartAnywhereAndStep) {
  // --array=1-4
  EXPECT_EQ(shard_of({{"SLURM_ARRAY_TASK_ID", "1"},
                      {"SLURM_ARRAY_TASK_MIN", "1"},
                      {"SLURM_ARRAY_TASK_COUNT", "4"}}),
            "1/4 Slurm");
  // --array=10-16:2 -> tasks 10, 12, 14, 16
  EXPECT_EQ(shard_of({{"SLURM_ARRAY_TASK_ID", "14"},
                      {"SLURM_ARRAY_TASK_MIN", "10"},
                      {"SLURM_ARRAY_TASK_STEP", "2"},
                      {"SLURM_ARRAY_TASK_COUNT", "4"}}),
            "3/4 Slurm");
}

TEST(CiShard, WrongVariablesAreErrorsNotAWholeSuite) {
  EXPECT_EQ(shard_of({{"CI_NODE_INDEX", "5"}, {"CI_NODE_TOTAL", "4"}}),
            "error: GitLab: CI_NODE_INDEX=5 CI_NODE_TOTAL=4 is not a shard of 4");
  EXPECT_EQ(shard_of({{"CI_NODE_INDEX", "0"}, {"CI_NODE_TOTAL", "4"}}),
            "error: GitLab: CI_NODE_INDEX=0 CI_NODE_TOTAL=4 is not a shard of 4");
  EXPECT_EQ(shard_of({{"CI_NODE_TOTAL", "4"}}),
            "error: GitLab: CI_NODE_INDEX and CI_NODE_TOTAL go together");
  EXPECT_EQ(shard_of({{"TEST_SHARD_INDEX", "x"}, {"TEST_TOTAL_SHARDS", "2"}}),
            "error: Bazel: TEST_SHARD_INDEX='x' is not a count");
  EXPECT_EQ(shard_of({{"JOB_COMPLETION_INDEX", "0"}}),
            "error: Kubernetes: JOB_COMPLETION_INDEX gives no total: --shard auto/N or "
            "CRAZYSIM_SHARD_TOTAL=N (the Job's completions)");
  EXPECT_EQ(shard_of({{"SLURM_ARRAY_TASK_ID", "3"},
                      {"SLURM_ARRAY_TASK_MIN", "0"},
                      {"SLURM_ARRAY_TASK_STEP", "2"},
                      {"SLURM_ARRAY_TASK_COUNT", "4"}}),
            "error: Slurm: SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 "
            "SLURM_ARRAY_TASK_STEP=2 is not a task of the array");
}

TEST(CiShard, BazelsStatusFileIsReported) {
  std::string error;
  auto s = ci_shard(env({{"TEST_SHARD_INDEX", "1"},
                         {"TEST_TOTAL_SHARDS", "3"},
                         {"TEST_SHARD_STATUS_FILE", "/tmp/status"}}),
                    {}, &error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->status_file, "/tmp/status");
  EXPECT_EQ(s->variables, "TEST_SHARD_INDEX=1 TEST_TOTAL_SHARDS=3");
}

}  // namespace
}  // namespace crazysim::cli
