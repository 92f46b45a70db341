// Battery compensation (motors.c's motorsCompensateBatteryVoltage) against the vendored
// release. motors.c is a driver (not in firmware.so), so the numbers are read from the
// release's platform_defaults_cf2.h (VMOTOR2THRUST0..3, THRUST_MIN, THRUST_MAX,
// THRUST2TORQUE of each propeller set, as float literals: strtof, as the compiler rounds
// them) and the function is restated here from its source as the reference: the supply
// below 2 V or the thrust (iThrust / 65535 * THRUST_MAX) below THRUST_MIN gives 0, else
// the cubic is inverted by Cardano's formula with libm's cbrtf and UINT16_MAX * (motor
// voltage / supply) is returned, truncated by the caller's conversion to uint32_t.
#include "firmware/battery_compensation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "tests/firmware/differential/real_firmware.h"

namespace crazysim::test {
namespace {

using fw::Propellers;

struct RealProps {
  float c0, c1, c2, c3, thrust_min, thrust_max, thrust2torque;
};

// The battery-compensated block of platform_defaults_cf2.h: its three branches in order
// (2.1+ propellers, the thrust upgrade kit, the legacy propellers).
std::map<Propellers, RealProps> read_real_props(const std::string& checkout, std::string* error) {
  std::ifstream in(checkout + "/src/platform/interface/platform_defaults_cf2.h");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::vector<std::pair<Propellers, std::string>> branches = {
      {Propellers::Cf21Plus, "defined(CONFIG_CRAZYFLIE_21_PLUS)"},
      {Propellers::ThrustUpgrade, "defined(CONFIG_CRAZYFLIE_THRUST_UPGRADE_KIT)"},
      {Propellers::Legacy, "defined(CONFIG_CRAZYFLIE_LEGACY_PROPELLERS)"}};
  std::map<Propellers, RealProps> out;
  for (std::size_t i = 0; i < branches.size(); ++i) {
    const auto start = text.find(branches[i].second);
    if (start == std::string::npos) {
      *error = "no branch " + branches[i].second;
      return {};
    }
    const auto end = i + 1 < branches.size() ? text.find(branches[i + 1].second, start)
                                             : text.find("#endif", start);
    const std::string block = text.substr(start, end - start);
    std::map<std::string, float> v;
    const std::regex def(R"(#define\s+(\w+)\s+(-?[0-9.eE+-]+)f)");
    for (std::sregex_iterator it(block.begin(), block.end(), def), e; it != e; ++it) {
      v[(*it)[1]] = std::strtof((*it)[2].str().c_str(), nullptr);
    }
    for (const char* name : {"VMOTOR2THRUST0", "VMOTOR2THRUST1", "VMOTOR2THRUST2", "VMOTOR2THRUST3",
                             "THRUST_MIN", "THRUST_MAX", "THRUST2TORQUE"}) {
      if (!v.count(name)) {
        *error = std::string("no ") + name + " under " + branches[i].second;
        return {};
      }
    }
    out[branches[i].first] = {v["VMOTOR2THRUST0"], v["VMOTOR2THRUST1"], v["VMOTOR2THRUST2"],
                              v["VMOTOR2THRUST3"], v["THRUST_MIN"],     v["THRUST_MAX"],
                              v["THRUST2TORQUE"]};
  }
  return out;
}

// The reference: motorsCompensateBatteryVoltage restated (see the file's comment).
std::uint32_t reference(const RealProps& t, float i_thrust, float supply) {
  if (supply < 2.0f) return 0;
  const float thrust = (i_thrust / 65535.0f) * t.thrust_max;
  if (thrust < t.thrust_min) return 0;
  const float p = -t.c2 / (3 * t.c3);
  const float q = p * p * p + (t.c2 * t.c1 - 3 * t.c3 * (t.c0 - thrust)) / (6 * t.c3 * t.c3);
  const float r = t.c1 / (3 * t.c3);
  const float qrp = std::sqrt(q * q + (r - p * p) * (r - p * p) * (r - p * p));
  const float v_motor = cbrtf(q + qrp) + cbrtf(q - qrp) + p;
  return static_cast<std::uint32_t>(65535.0f * (v_motor / supply));
}

TEST(RealBatteryCompensation, TheReleasesNumbersAndFormula) {
  const std::string checkout = RealFirmware::checkout();
  if (checkout.empty()) {
    GTEST_SKIP() << "SKIP: no vendored crazyflie-firmware release "
                    "(../shared/vendor/crazyflie-firmware); its numbers are not compared";
  }
  std::string error;
  const auto real = read_real_props(checkout, &error);
  ASSERT_EQ(real.size(), 3u) << error;
  std::mt19937 rng(4);
  for (const auto& [props, t] : real) {
    const fw::PropTable mine = fw::prop_table(props);
    EXPECT_EQ(static_cast<float>(mine.c0), t.c0);
    EXPECT_EQ(static_cast<float>(mine.c1), t.c1);
    EXPECT_EQ(static_cast<float>(mine.c2), t.c2);
    EXPECT_EQ(static_cast<float>(mine.c3), t.c3);
    EXPECT_EQ(static_cast<float>(mine.thrust_min_n), t.thrust_min);
    EXPECT_EQ(static_cast<float>(mine.thrust_max_n), t.thrust_max);
    EXPECT_EQ(static_cast<float>(mine.thrust2torque_m), t.thrust2torque);

    const fw::BatteryCompensation bc(mine);
    long differ = 0, n = 0, max_diff = 0;
    auto compare = [&](int pwm, float vbat) {
      const long want = reference(t, static_cast<float>(pwm), vbat);
      const long got = bc.compensate(pwm, vbat);
      max_diff = std::max(max_diff, std::labs(want - got));
      differ += want != got;
      ++n;
    };
    // Every command at three batteries, the threshold's neighbourhood, random ones.
    for (int pwm = 0; pwm <= 65535; ++pwm) {
      for (float vbat : {4.2f, 3.7f, 3.05f}) compare(pwm, vbat);
    }
    for (int i = 0; i < 200000; ++i) {
      compare(std::uniform_int_distribution<int>(0, 65535)(rng),
              std::uniform_real_distribution<float>(1.9f, 4.3f)(rng));
    }
    std::cout << "props " << static_cast<int>(props) << ": " << n << " cases, " << differ
              << " differ, by at most " << max_diff << " count\n";
    // crazysim's cube root is within an ulp of cbrtf (tests/firmware/battery_compensation):
    // one count at most, rarely.
    EXPECT_LE(max_diff, 1);
    EXPECT_LT(differ, n / 1000);
  }
}

}  // namespace
}  // namespace crazysim::test
