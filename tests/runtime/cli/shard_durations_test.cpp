#include "runtime/cli/shard_durations.h"

#include <gtest/gtest.h>

namespace crazysim::cli {
namespace {

TEST(ShardDurations, LongestFirstToTheLeastLoadedShard) {
  const Durations d = {{"a.scn", 9}, {"b.scn", 5}, {"c.scn", 4}, {"d.scn", 3}, {"e.scn", 2}};
  const auto s = balanced_shards({"a.scn", "b.scn", "c.scn", "d.scn", "e.scn"}, d, 2);
  // a(9) -> 1; b(5) -> 2; c(4) -> 2 (5 < 9); d(3) -> 1 (9 = 9: the lower K); e(2) -> 2.
  EXPECT_EQ(s.at("a.scn"), 1);
  EXPECT_EQ(s.at("b.scn"), 2);
  EXPECT_EQ(s.at("c.scn"), 2);
  EXPECT_EQ(s.at("d.scn"), 1);
  EXPECT_EQ(s.at("e.scn"), 2);
}

TEST(ShardDurations, MissingFilesCountAsTheMedianAndTiesGoByKey) {
  const Durations d = {{"a.scn", 1}, {"b.scn", 3}, {"c.scn", 8}};
  EXPECT_DOUBLE_EQ(median_duration({"a.scn", "b.scn", "c.scn", "new.scn"}, d), 3);
  EXPECT_DOUBLE_EQ(median_duration({"x.scn"}, {}), 1);
  // new.scn counts 3 s, as b.scn: b before new by key. c(8) -> 1; b(3) -> 2; new(3) -> 2;
  // a(1) -> 2 (6 < 8).
  const auto s = balanced_shards({"a.scn", "b.scn", "c.scn", "new.scn"}, d, 2);
  EXPECT_EQ(s.at("c.scn"), 1);
  EXPECT_EQ(s.at("b.scn"), 2);
  EXPECT_EQ(s.at("new.scn"), 2);
  EXPECT_EQ(s.at("a.scn"), 2);
  EXPECT_EQ(s, balanced_shards({"a.scn", "b.scn", "c.scn", "new.scn"}, d, 2));
}

TEST(ShardDurations, TheTimingFileReadsBack) {
  const Durations d = {{"paper/circle.scn", 1.23456}, {"show.scn", 0.2}};
  std::string error;
  auto back = parse_durations(durations_json(d), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_DOUBLE_EQ(back->at("paper/circle.scn"), 1.235);
  EXPECT_DOUBLE_EQ(back->at("show.scn"), 0.2);
  EXPECT_FALSE(parse_durations("{\"scenarios\": []}", &error));
  EXPECT_FALSE(parse_durations("{\"durations_s\": {\"a.scn\": -1}}", &error));
  EXPECT_EQ(error, "\"a.scn\" is not a duration in seconds");
}

}  // namespace
}  // namespace crazysim::cli
