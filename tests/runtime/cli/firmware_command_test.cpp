// `crazysim firmware params|logs`: one entry a line, tab-separated, matching the
// firmware's own tables (the binary is run as users run it).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"

namespace crazysim::cli {
namespace {

std::string run(const std::string& args, int* status) {
  std::string out;
  FILE* p = popen((std::string(CRAZYSIM_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = pclose(p);
  return out;
}

std::vector<std::vector<std::string>> rows(const std::string& text) {
  std::vector<std::vector<std::string>> r;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::size_t start = 0, tab;
    while ((tab = line.find('\t', start)) != std::string::npos) {
      f.push_back(line.substr(start, tab - start));
      start = tab + 1;
    }
    f.push_back(line.substr(start));
    r.push_back(f);
  }
  return r;
}

TEST(FirmwareCommand, ParamsListEveryParamWithTypeAndDefault) {
  int status = -1;
  const auto table = rows(run("firmware params", &status));
  EXPECT_EQ(status, 0);
  fw::Crazyflie cf{fw::PlatformConfig{}};
  ASSERT_EQ(table.size(), cf.stack().registry.params().size());
  std::map<std::string, std::vector<std::string>> by_name;
  for (const auto& r : table) {
    ASSERT_EQ(r.size(), 6u);
    EXPECT_FALSE(r[5].empty()) << r[0] << " has no description";
    by_name[r[0]] = r;
  }
  EXPECT_EQ(by_name["pm.lowVoltage"][3], "core,persistent");
  EXPECT_EQ(by_name["pm.lowVoltage"][4], "V");
  EXPECT_EQ(by_name["pid_rate.roll_kp"][1], "float");
  EXPECT_EQ(by_name["pid_rate.roll_kp"][2], "250");
  EXPECT_EQ(by_name["pid_rate.yaw_ki"][2], "16.7");
  EXPECT_EQ(by_name["posCtlPid.thrustBase"][1], "uint16_t");
  EXPECT_EQ(by_name["posCtlPid.thrustBase"][2], "36000");
  EXPECT_EQ(by_name["ctrlMel.kp_xy"][2], "0.4");
  EXPECT_EQ(by_name["stabilizer.controller"][1], "uint8_t");
  EXPECT_EQ(by_name["hlCommander.vtoff"][2], "0.5");
  EXPECT_EQ(by_name.count("kalman.pNAcc_xy"), 1u);
}

TEST(FirmwareCommand, LogsListEveryVariableWithType) {
  int status = -1;
  const auto table = rows(run("firmware logs", &status));
  EXPECT_EQ(status, 0);
  fw::Crazyflie cf{fw::PlatformConfig{}};
  ASSERT_EQ(table.size(), cf.stack().registry.logs().size());
  std::map<std::string, std::string> type;
  for (const auto& r : table) {
    ASSERT_EQ(r.size(), 4u);
    EXPECT_FALSE(r[3].empty()) << r[0] << " has no description";
    type[r[0]] = r[1];
  }
  EXPECT_EQ(type["stateEstimate.z"], "float");
  EXPECT_EQ(type["ctrltarget.x"], "float");
  EXPECT_EQ(type["motor.m1"], "uint16_t");
  EXPECT_EQ(type["pm.vbat"], "float");
  EXPECT_EQ(type["supervisor.info"], "uint16_t");
}

TEST(FirmwareCommand, NeedsASubcommand) {
  int status = 0;
  run("firmware", &status);
  EXPECT_NE(status, 0);
}

}  // namespace
}  // namespace crazysim::cli
