// A drone flying the vendored crazyflie-firmware release (../shared/vendor), built by
// runtime/fwbuild and booted by runtime/fwloop on simulated time, in closed loop with the
// world's physics and sensors: it boots and passes its own self test, takes off under its
// own high-level commander to the commanded height with poses from a motion capture over
// CRTP, lands, gives the same motors tick for tick on a second run, and a failed ASSERT in
// it is a stop naming its file:line. Skipped (with the reason) without the checkout.
#include "runtime/fwloop/checkout_drone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "dsl/scenario.h"
#include "runtime/client/packets.h"
#include "runtime/fwbuild/firmware_build.h"
#include "runtime/sensors/sensor_suite.h"
#include "runtime/world/world.h"

namespace crazysim::rt::fwloop {
namespace {

namespace fs = std::filesystem;
namespace packets = client::packets;

std::string checkout() {
  for (const std::string& c :
       {std::string(CRAZYSIM_SOURCE_DIR) + "/../shared/vendor/crazyflie-firmware",
        std::string("/work/shared/vendor/crazyflie-firmware")}) {
    if (fs::exists(fs::path(c) / "src" / "modules" / "src" / "system.c")) return c;
  }
  return "";
}

// The release's module, built once per test binary (cached across runs).
const std::string& module() {
  static const std::string path = [] {
    const std::string dir = checkout();
    if (dir.empty()) return std::string();
    fwbuild::FirmwareBuildOptions o;
    o.jobs = 2;
    const fwbuild::FirmwareBuildResult r = fwbuild::build_firmware(dir, o);
    return r.module;
  }();
  return path;
}

#define REQUIRE_CHECKOUT()                                                                  \
  if (checkout().empty())                                                                   \
    GTEST_SKIP() << "the vendored crazyflie-firmware release (../shared/vendor) is absent"; \
  ASSERT_FALSE(module().empty()) << "the release did not build"

DroneBodyConfig at_origin() { return DroneBodyConfig{}; }

// One drone on the release in the world, flown tick by tick as the simulation does: the
// firmware's tick with the sensors of the last step, its motors to the world, a step.
struct Flight {
  World world{dsl::WorldSpec{}, {at_origin()}, 1};
  SensorSuite sensors{dsl::WorldSpec{}, 1, 0, SensorDecks{}};
  std::unique_ptr<CheckoutDrone> cf;
  std::uint64_t tick = 0;
  std::vector<std::array<std::uint16_t, 4>> motors;
  std::string console;  // what the firmware printed after boot

  explicit Flight(bool mocap_lab = true) {
    std::string error;
    CheckoutDrone::Config c;
    c.name = "cf1";
    cf = CheckoutDrone::load(module(), c, &error);
    if (!cf) {
      ADD_FAILURE() << error;
      return;
    }
    SensorSuite boot_sensors{dsl::WorldSpec{}, 2, 0, SensorDecks{}};
    const DroneTruth rest = world.truth(0);
    const auto at_rest = [&](std::uint64_t t, fw::SensorInput& s) {
      boot_sensors.sample(t, rest, s);
    };
    if (!cf->boot(at_rest, &error)) {
      ADD_FAILURE() << error;
    }
    // What a motion-capture lab configures: the Kalman filter.
    if (mocap_lab) {
      EXPECT_TRUE(cf->set_param("stabilizer.estimator", 2));
    }
  }

  void step() {
    const DroneTruth& t = world.truth(0);
    fw::SensorInput s;
    sensors.sample(tick, t, s);
    // A motion capture at 100 Hz: the true pose over the radio.
    if (tick % 10 == 0) {
      const Eigen::Quaterniond& q = t.attitude;
      cf->receive(packets::ext_pose(t.position_m.x(), t.position_m.y(), t.position_m.z(),
                                    {q.x(), q.y(), q.z(), q.w()}));
    }
    cf->tick(s);
    for (const auto& p : cf->outbox()) {
      if (p.port() == 0) console.append(reinterpret_cast<const char*>(p.data.data()), p.size);
    }
    cf->outbox().clear();
    motors.push_back(cf->motor_pwm());
    world.begin_tick(static_cast<dsl::SimTime>(tick) * World::kStep);
    world.set_motor_pwm(0, cf->motor_pwm());
    for (int p = 0; p < world.partition_count(); ++p) world.step_partition(p);
    world.end_tick();
    ++tick;
  }
  void fly_ms(int ms) {
    for (int i = 0; i < ms; ++i) step();  // a stopped drone is not called: it falls
  }
  double z() const { return world.truth(0).position_m.z(); }
};

TEST(CheckoutDrone, TheReleaseBootsPassesItsSelfTestAndCalibrates) {
  REQUIRE_CHECKOUT();
  Flight f;
  ASSERT_TRUE(f.cf);
  EXPECT_FALSE(f.cf->stopped()) << f.cf->stop_detail();
  EXPECT_EQ(f.cf->param("system.selftestPassed"), 1.0);
  // The registry is the firmware's TOC, entry for entry: a param's index is its CRTP id.
  ASSERT_EQ(f.cf->registry().params().size(), f.cf->toc().params.size());
  EXPECT_EQ(f.cf->registry().params()[7].full_name(), f.cf->toc().params[7].full_name());
  // sensors_bmi088_bmp3xx's start-up wait (1 s), then 512 samples and > 1 s for the bias.
  EXPECT_GT(f.cf->boot_ticks(), 1500);
  EXPECT_LT(f.cf->boot_ticks(), 4000);
  // The firmware's own TOC, with the simulated drivers' groups.
  EXPECT_TRUE(f.cf->value("motor.m1", false).has_value());
  EXPECT_TRUE(f.cf->value("stateEstimate.z", false).has_value());
  EXPECT_TRUE(f.cf->value("motorPowerSet.enable", true).has_value());
}

TEST(CheckoutDrone, TakesOffToTheCommandedHeightAndLands) {
  REQUIRE_CHECKOUT();
  Flight f;
  ASSERT_TRUE(f.cf);
  f.fly_ms(1000);  // the Kalman filter settles on the poses
  EXPECT_LT(f.z(), 0.03);
  f.cf->receive(packets::hl_takeoff(0.5, 2.0));
  f.fly_ms(4000);
  ASSERT_FALSE(f.cf->stopped()) << f.cf->stop_detail();
  EXPECT_NE(f.console.find("Using Kalman (2) estimator"), std::string::npos) << f.console;
  EXPECT_NEAR(f.z(), 0.5, 0.05) << "stateEstimate.z " << *f.cf->value("stateEstimate.z", false);
  EXPECT_NEAR(*f.cf->value("stateEstimate.z", false), f.z(), 0.03);
  EXPECT_LT(std::hypot(f.world.truth(0).position_m.x(), f.world.truth(0).position_m.y()), 0.05);
  f.cf->receive(packets::hl_land(0.0, 2.0));
  f.fly_ms(3000);
  EXPECT_LT(f.z(), 0.02);
}

TEST(CheckoutDrone, TheSameFlightGivesTheSameMotorsTickForTick) {
  REQUIRE_CHECKOUT();
  Flight a, b;
  ASSERT_TRUE(a.cf && b.cf);  // two private copies in one process, each its own globals
  a.fly_ms(1000);
  b.fly_ms(1000);
  a.cf->receive(packets::hl_takeoff(0.5, 1.0));
  b.cf->receive(packets::hl_takeoff(0.5, 1.0));
  a.fly_ms(1500);
  b.fly_ms(1500);
  EXPECT_EQ(a.cf->boot_ticks(), b.cf->boot_ticks());
  ASSERT_EQ(a.motors.size(), b.motors.size());
  EXPECT_TRUE(a.motors == b.motors);
  EXPECT_GT(a.z(), 0.3);
}

TEST(CheckoutDrone, AFailedAssertStopsTheDroneNamingTheFirmwaresFileAndLine) {
  REQUIRE_CHECKOUT();
  Flight f;
  ASSERT_TRUE(f.cf);
  f.fly_ms(1000);
  f.cf->receive(packets::hl_takeoff(0.5, 1.0));
  f.fly_ms(1500);
  ASSERT_GT(f.z(), 0.3);
  // system.doAssert, a param of the release's system.c: writing 1 runs ASSERT_FAILED().
  const auto& params = f.cf->toc().params;
  int id = -1;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].full_name() == "system.doAssert") id = static_cast<int>(i);
  ASSERT_GE(id, 0);
  const std::uint8_t write[3] = {static_cast<std::uint8_t>(id & 0xff),
                                 static_cast<std::uint8_t>(id >> 8), 1};
  f.cf->receive(fw::CrtpPacket::make(fw::CrtpPort::Param, 2, write, sizeof write));
  f.fly_ms(200);
  ASSERT_TRUE(f.cf->stopped());
  EXPECT_EQ(f.cf->stop_kind(), "firmware_assert");
  EXPECT_NE(f.cf->stop_detail().find("cf1"), std::string::npos) << f.cf->stop_detail();
  EXPECT_NE(f.cf->stop_detail().find("src/modules/src/system.c:"), std::string::npos)
      << f.cf->stop_detail();
  EXPECT_EQ(f.cf->motor_pwm(), (std::array<std::uint16_t, 4>{0, 0, 0, 0}));
  f.fly_ms(1500);  // the stopped drone falls: nothing drives its motors
  EXPECT_LT(f.z(), 0.05);
}

// A param with a change callback set before the flight (a block's `param` line): the
// callback runs, as after a client's write. system.doAssert's runs ASSERT_FAILED().
TEST(CheckoutDrone, ABlockParamWithACallbackRunsIt) {
  REQUIRE_CHECKOUT();
  Flight f;
  ASSERT_TRUE(f.cf);
  ASSERT_TRUE(f.cf->set_param("system.doAssert", 1));
  EXPECT_FALSE(f.cf->stopped());
  f.fly_ms(20);
  ASSERT_TRUE(f.cf->stopped());
  EXPECT_EQ(f.cf->stop_kind(), "firmware_assert");
  EXPECT_NE(f.cf->stop_detail().find("src/modules/src/system.c:"), std::string::npos)
      << f.cf->stop_detail();
  // One without a callback is only written: the flight goes on.
  Flight g;
  ASSERT_TRUE(g.cf);
  ASSERT_TRUE(g.cf->set_param("stabilizer.controller", 2));
  g.fly_ms(20);
  EXPECT_FALSE(g.cf->stopped());
  EXPECT_EQ(g.cf->param("stabilizer.controller"), 2.0);
}

int mappings() {
  std::ifstream f("/proc/self/maps");
  int n = 0;
  for (std::string line; std::getline(f, line);) ++n;
  return n;
}

TEST(CheckoutDrone, AGoneDroneLeavesNoMappingBehind) {
  REQUIRE_CHECKOUT();
  { Flight warm_up; }  // the chip's memory is mapped once per process
  const int before = mappings();
  for (int k = 0; k < 3; ++k) {
    Flight f;
    ASSERT_TRUE(f.cf);
    f.fly_ms(100);
  }
  EXPECT_EQ(mappings(), before);  // its module and its tasks' stacks are given back
}

}  // namespace
}  // namespace crazysim::rt::fwloop

namespace crazysim::rt::fwloop {
namespace {

// A param's index in the firmware's TOC (its CRTP id), or -1.
int param_id(const Flight& f, const std::string& name) {
  const auto& params = f.cf->toc().params;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].full_name() == name) return static_cast<int>(i);
  return -1;
}

// Sends a param misc-channel request (`command`, the param's id) as a client does and runs
// the firmware (the drone at rest, the world not stepped) until its answer, at most 50 ms.
std::optional<fw::CrtpPacket> param_misc(Flight& f, std::uint8_t command, int id) {
  const std::uint8_t ask[3] = {command, static_cast<std::uint8_t>(id & 0xff),
                               static_cast<std::uint8_t>(id >> 8)};
  f.cf->receive(fw::CrtpPacket::make(fw::CrtpPort::Param, 3, ask, sizeof ask));
  std::optional<fw::CrtpPacket> answer;
  for (int ms = 0; ms < 50 && !answer; ++ms) {
    fw::SensorInput s;
    f.sensors.sample(f.tick++, f.world.truth(0), s);
    f.cf->tick(s);
    for (const auto& p : f.cf->outbox())
      if (!answer && p.port() == 2 && p.channel() == 3 && p.size >= 4 && p.data[0] == command)
        answer = p;
    f.cf->outbox().clear();
  }
  return answer;
}

// A param's default value is its value in the firmware image, not its current one: the
// client's "reset to default" (cflib's get_default_value, MISC_GET_DEFAULT_VALUE_V2)
// reads it through param_logic.c's _sidata, which the loader fills as it maps the copy.
TEST(CheckoutDrone, AParamsDefaultValueIsTheImagesNotTheCurrentOne) {
  REQUIRE_CHECKOUT();
  Flight f(false);
  ASSERT_TRUE(f.cf);
  const int id = param_id(f, "posCtlPid.xKp");
  ASSERT_GE(id, 0);
  const double initial = *f.cf->param("posCtlPid.xKp");
  ASSERT_TRUE(f.cf->set_param("posCtlPid.xKp", initial + 1.5));
  f.fly_ms(10);
  const auto p = param_misc(f, 8 /* MISC_GET_DEFAULT_VALUE_V2 */, id);
  ASSERT_TRUE(p) << "no answer to MISC_GET_DEFAULT_VALUE_V2";
  ASSERT_GE(p->size, 8);
  EXPECT_EQ(p->data[1] | (p->data[2] << 8), id);
  EXPECT_EQ(p->data[3], 0);  // success
  float v = 0;
  std::memcpy(&v, &p->data[4], sizeof v);
  EXPECT_FLOAT_EQ(v, static_cast<float>(initial));
  EXPECT_DOUBLE_EQ(*f.cf->param("posCtlPid.xKp"), initial + 1.5);  // still the written one
}

// `stored` on a checkout: the value is the param's now, and the firmware's own storage
// holds it, as its persistent-state query (MISC_PERSISTENT_GET_STATE, cflib's
// get_persistent_state) answers: stored, with the image's default beside it.
TEST(CheckoutDrone, AStoredParamIsInTheFirmwaresOwnStorage) {
  REQUIRE_CHECKOUT();
  Flight f(false);
  ASSERT_TRUE(f.cf);
  const int id = param_id(f, "pm.lowVoltage");
  ASSERT_GE(id, 0);
  const double initial = *f.cf->param("pm.lowVoltage");
  EXPECT_FALSE(f.cf->store_param("commander.enHighLevel", 1));  // not a persistent param
  ASSERT_TRUE(f.cf->store_param("pm.lowVoltage", 3.3));
  EXPECT_FLOAT_EQ(static_cast<float>(*f.cf->param("pm.lowVoltage")), 3.3f);
  f.fly_ms(20);
  const auto p = param_misc(f, 4 /* MISC_PERSISTENT_GET_STATE */, id);
  ASSERT_TRUE(p) << "no answer to MISC_PERSISTENT_GET_STATE";
  ASSERT_EQ(p->data[3], 1) << "not stored";  // PARAM_PERSISTENT_STORED
  ASSERT_EQ(p->size, 12);                    // default then stored value, floats
  float def = 0, stored = 0;
  std::memcpy(&def, &p->data[4], 4);
  std::memcpy(&stored, &p->data[8], 4);
  EXPECT_FLOAT_EQ(def, static_cast<float>(initial));
  EXPECT_FLOAT_EQ(stored, 3.3f);
}

}  // namespace
}  // namespace crazysim::rt::fwloop
