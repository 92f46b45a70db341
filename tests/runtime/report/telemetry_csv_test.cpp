#include "runtime/report/telemetry_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "tests/runtime/report/sample_run.h"

namespace crazysim::rt::report {
namespace {

TEST(TelemetryCsv, OneRowPerDroneAndSample) {
  RunResult r = testing::sample_run();
  std::string csv = traces_csv(r);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,drone,x_m,y_m,z_m,ref_x_m,ref_y_m,ref_z_m,tracking_error_m");
  int rows = 0;
  std::string first;
  while (std::getline(in, line)) {
    if (rows == 0) first = line;
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line;
  }
  EXPECT_EQ(rows, 2 * 1001);
  EXPECT_EQ(first, "0.000,cf1,0.500000,0.000000,0.000000,,,,");  // no reference before 2 s
}

TEST(TelemetryCsv, RadioCountersOneRowPerDroneAndDirection) {
  const std::string csv = radio_csv(testing::sample_run());
  EXPECT_EQ(csv,
            "drone,radio,direction,sent,delivered,retried,lost,latency_p50_ms,latency_p99_ms,"
            "latency_max_ms\n"
            "cf1,0,uplink,1000,990,25,10,3,6,7\n"
            "cf1,0,downlink,3000,2997,40,2,3,4,4\n"
            "cf2,0,uplink,1000,990,25,10,3,6,7\n"
            "cf2,0,downlink,3000,2997,40,2,3,4,4\n");
}

TEST(TelemetryCsv, CellsAreEscaped) {
  EXPECT_EQ(csv_text("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_text("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_text("cf1"), "cf1");
  EXPECT_EQ(csv_number(NAN), "");
  EXPECT_EQ(csv_number(-1e-9, 3), "0.000");
  EXPECT_EQ(csv_number(1.25, 2), "1.25");
}

}  // namespace
}  // namespace crazysim::rt::report
