#include "runtime/client/toc.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

namespace crazysim::client {
namespace {

TEST(ClientToc, ParamTypesRoundTrip) {
  std::uint8_t b[8];
  double v = 0;
  for (std::uint8_t type : {0x00, 0x01, 0x02, 0x08, 0x09, 0x0A, 0x06, 0x07, 0x46, 0x48}) {
    ASSERT_TRUE(encode_param(type, type & 0x08 ? 200 : -100, b)) << int(type);
    ASSERT_TRUE(decode_param(type, b, v));
    EXPECT_EQ(v, type & 0x08 ? 200 : -100) << int(type);
  }
  EXPECT_EQ(param_type_size(0x08), 1);
  EXPECT_EQ(param_type_size(0x06), 4);
  EXPECT_EQ(param_type_size(0x07), 8);
  ASSERT_TRUE(encode_param(0x06, 2.5, b));
  float f;
  std::memcpy(&f, b, 4);
  EXPECT_EQ(f, 2.5f);
}

TEST(ClientToc, LogTypes) {
  const std::uint8_t u16[] = {0x34, 0x12};
  double v = 0;
  ASSERT_TRUE(decode_log(2, u16, v));
  EXPECT_EQ(v, 0x1234);
  const std::uint8_t i8[] = {0xFF};
  ASSERT_TRUE(decode_log(4, i8, v));
  EXPECT_EQ(v, -1);
  const std::uint16_t half_one = 0x3C00, half_minus_two = 0xC000;
  EXPECT_EQ(half_to_float(half_one), 1.0f);
  EXPECT_EQ(half_to_float(half_minus_two), -2.0f);
  EXPECT_EQ(log_type_size(7), 4);
  EXPECT_EQ(log_type_size(8), 2);
  EXPECT_FALSE(decode_log(9, i8, v));
}

TEST(ClientToc, CacheByKindAndCrcInMemoryAndOnDisk) {
  Toc toc;
  toc.crc = 0xDEADBEEF;
  toc.elements = {{0, 0x06, "pid_rate", "roll_kp"}, {1, 0x08, "stabilizer", "estimator"}};
  EXPECT_EQ(toc.find("stabilizer.estimator")->id, 1);
  EXPECT_EQ(toc.by_id(0)->name, "roll_kp");
  EXPECT_EQ(toc.find("nope.nope"), nullptr);

  const auto dir =
      std::filesystem::temp_directory_path() / ("crazysim-toc-cache-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    TocCache cache(dir.string());
    EXPECT_FALSE(cache.get("param", 0xDEADBEEF));
    cache.put("param", toc);
    EXPECT_FALSE(cache.get("log", 0xDEADBEEF));  // kinds are apart
    EXPECT_TRUE(cache.get("param", 0xDEADBEEF));
  }
  TocCache fresh(dir.string());  // a new program finds it on disk
  const auto again = fresh.get("param", 0xDEADBEEF);
  ASSERT_TRUE(again);
  ASSERT_EQ(again->elements.size(), 2u);
  EXPECT_EQ(again->elements[1].full_name(), "stabilizer.estimator");
  EXPECT_EQ(again->elements[1].type, 0x08);
  EXPECT_EQ(fresh.hits(), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace crazysim::client
