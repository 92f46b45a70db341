#include "runtime/cli/suite_inputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace crazysim::cli {
namespace {

namespace fs = std::filesystem;

class SuiteInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/crazysim-inputs-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    root_ = tmpl;
    for (const char* f : {"suite/b.scn", "suite/a.scn", "suite/deep/er/c.scn", "suite/_common.scn",
                          "suite/notes.txt", "other/x.scn", "other/y.scn"}) {
      fs::create_directories(fs::path(root_ + "/" + f).parent_path());
      std::ofstream(root_ + "/" + f) << "scenario \"x\"\n";
    }
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string root_;
};

TEST_F(SuiteInputs, DirectoriesAreSearchedRecursivelyInSortedOrder) {
  ExpandedInputs in = expand_inputs({root_ + "/suite"});
  EXPECT_TRUE(in.errors.empty());
  EXPECT_EQ(in.files, (std::vector<std::string>{root_ + "/suite/a.scn", root_ + "/suite/b.scn",
                                                root_ + "/suite/deep/er/c.scn"}));
}

TEST_F(SuiteInputs, GlobsFilesAndDuplicates) {
  ExpandedInputs in = expand_inputs({root_ + "/other/*.scn", root_ + "/other/x.scn",
                                     root_ + "/suite/../other/y.scn", root_ + "/suite/b.scn"});
  EXPECT_TRUE(in.errors.empty());
  EXPECT_EQ(in.files, (std::vector<std::string>{root_ + "/other/x.scn", root_ + "/other/y.scn",
                                                root_ + "/suite/b.scn"}));
}

TEST_F(SuiteInputs, NothingMatchingIsAnError) {
  ExpandedInputs in = expand_inputs({root_ + "/nope/*.scn", root_ + "/suite/deep/er/c.scn"});
  ASSERT_EQ(in.errors.size(), 1u);
  EXPECT_NE(in.errors[0].find("nothing matches"), std::string::npos);
  EXPECT_EQ(in.files.size(), 1u);
  fs::create_directories(root_ + "/empty");
  EXPECT_EQ(expand_inputs({root_ + "/empty"}).errors.size(), 1u);
  // A missing plain file is kept: loading it gives a located error with its name.
  EXPECT_EQ(expand_inputs({root_ + "/missing.scn"}).files.size(), 1u);
}

TEST(Shard, ParsesKOverN) {
  auto s = parse_shard("2/3");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->count, 3);
  for (const char* bad : {"", "3", "0/3", "4/3", "1/0", "a/b", "1/", "/2", "-1/2", "1/2/3", "1 /2"})
    EXPECT_FALSE(parse_shard(bad)) << bad;
}

TEST(Shard, ShardsPartitionTheRunsWhateverTheirOrder) {
  std::vector<std::pair<std::string, std::string>> runs;
  for (int f = 0; f < 20; ++f)
    for (int v = 0; v < 4; ++v)
      runs.push_back({"scenarios/s" + std::to_string(f) + ".scn",
                      v ? "latency=" + std::to_string(v * 10) + "ms" : ""});
  std::set<std::pair<std::string, std::string>> all;
  for (int k = 1; k <= 3; ++k) {
    int n = 0;
    for (const auto& [file, variant] : runs)
      if (in_shard({k, 3}, file, variant)) {
        EXPECT_TRUE(all.insert({file, variant}).second) << "in two shards: " << file << variant;
        ++n;
      }
    EXPECT_GT(n, 10) << "shard " << k << " of 3 holds only " << n << " of 80 runs";
  }
  EXPECT_EQ(all.size(), runs.size());
  EXPECT_EQ(run_hash("a.scn", "x"), run_hash("a.scn", "x"));
  EXPECT_NE(run_hash("a.scn", "x"), run_hash("a.scnx", ""));
  EXPECT_TRUE(in_shard({1, 1}, "a", "b"));
}

}  // namespace
}  // namespace crazysim::cli
