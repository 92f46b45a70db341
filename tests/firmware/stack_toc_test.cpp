// The simulated firmware's TOC against the real one's (tests/firmware/data/firmware_toc_*.tsv,
// the names bitcraze/crazyflie-firmware 2a18fc29 registers unconditionally): every real name
// served has the real type and flags, the share served is at least the floor below, and every
// name served that is not on the list is one the real firmware has too (data/extras).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "firmware/stack.h"

namespace crazysim::fw {
namespace {

struct RealEntry {
  std::string type, flags, source;
};

std::map<std::string, RealEntry> load(const std::string& file) {
  std::ifstream in(std::string(CRAZYSIM_SOURCE_DIR) + "/tests/firmware/data/" + file);
  std::map<std::string, RealEntry> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string name;
    RealEntry e;
    std::getline(s, name, '\t');
    std::getline(s, e.type, '\t');
    std::getline(s, e.flags, '\t');
    std::getline(s, e.source, '\t');
    out[name] = e;
  }
  return out;
}

std::set<std::string> load_extras() {
  std::ifstream in(std::string(CRAZYSIM_SOURCE_DIR) +
                   "/tests/firmware/data/firmware_toc_extras.tsv");
  std::set<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    out.insert(line.substr(0, line.find('\t')));
  }
  return out;
}

std::string type_word(VarType t) {
  std::string s = var_type_name(t);
  return s == "float" ? s : s.substr(0, s.size() - 2);  // "uint8_t" -> "uint8"
}

std::string flag_words(const ParamEntry& p) {
  std::vector<std::string> f;
  if (p.flags & kParamCore) f.push_back("core");
  if (p.flags & kParamReadOnly) f.push_back("ro");
  if (p.flags & kParamPersistent) f.push_back("persistent");
  if (f.empty()) return "-";
  std::string s = f[0];
  for (std::size_t i = 1; i < f.size(); ++i) s += "," + f[i];
  return s;
}

// The share of the real names served; raise it as names land (the target is 95 %).
constexpr double kParamFloor = 1.0, kLogFloor = 1.0;

TEST(StackToc, ParamsHaveTheRealTypesAndFlags) {
  const auto real = load("firmware_toc_params.tsv");
  ASSERT_GT(real.size(), 250u);
  const auto extras = load_extras();
  Crazyflie cf{PlatformConfig{}};
  int served = 0;
  std::string missing;
  for (const auto& [name, e] : real) {
    const int i = cf.stack().registry.find_param(name);
    if (i < 0) {
      missing += " " + name;
      continue;
    }
    ++served;
    const ParamEntry& p = cf.stack().registry.params()[static_cast<std::size_t>(i)];
    EXPECT_EQ(type_word(p.type), e.type) << name << " (" << e.source << ")";
    EXPECT_EQ(flag_words(p), e.flags) << name << " (" << e.source << ")";
  }
  for (const auto& p : cf.stack().registry.params()) {
    EXPECT_TRUE(real.count(p.full_name()) || extras.count(p.full_name()))
        << p.full_name() << " is neither on the real list nor in data/firmware_toc_extras.tsv";
  }
  const double share = static_cast<double>(served) / static_cast<double>(real.size());
  std::printf("params: %d of %zu real names served (%.1f %%); missing:%s\n", served, real.size(),
              100 * share, missing.c_str());
  EXPECT_GE(share, kParamFloor);
}

TEST(StackToc, LogsHaveTheRealTypes) {
  const auto real = load("firmware_toc_logs.tsv");
  ASSERT_GT(real.size(), 400u);
  const auto extras = load_extras();
  Crazyflie cf{PlatformConfig{}};
  int served = 0;
  std::string missing;
  for (const auto& [name, e] : real) {
    const int i = cf.stack().registry.find_log(name);
    if (i < 0) {
      missing += " " + name;
      continue;
    }
    ++served;
    const LogEntry& l = cf.stack().registry.logs()[static_cast<std::size_t>(i)];
    EXPECT_EQ(type_word(l.type), e.type) << name << " (" << e.source << ")";
  }
  for (const auto& l : cf.stack().registry.logs()) {
    EXPECT_TRUE(real.count(l.full_name()) || extras.count(l.full_name()))
        << l.full_name() << " is neither on the real list nor in data/firmware_toc_extras.tsv";
  }
  const double share = static_cast<double>(served) / static_cast<double>(real.size());
  std::printf("logs: %d of %zu real names served (%.1f %%); missing:%s\n", served, real.size(),
              100 * share, missing.c_str());
  EXPECT_GE(share, kLogFloor);
}

TEST(StackToc, EveryNameHasADescription) {
  for (bool flow : {false, true}) {
    PlatformConfig config;
    config.flow_deck = flow;
    Crazyflie cf{config};
    for (const auto& p : cf.stack().registry.params())
      EXPECT_FALSE(p.description.empty()) << "param " << p.full_name();
    for (const auto& l : cf.stack().registry.logs())
      EXPECT_FALSE(l.description.empty()) << "log " << l.full_name();
  }
}

}  // namespace
}  // namespace crazysim::fw
