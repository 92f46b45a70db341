// The example apps of examples/apps do what their comments say, in a simulated drone.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "firmware/crazyflie.h"
#include "firmware/param_store.h"
#include "firmware/stack.h"
#include "runtime/apps/fleet_apps.h"
#include "runtime/world/world.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt::apps {
namespace {

using rt::testing::load;

std::string example(const std::string& app) {
  return std::string(CRAZYSIM_SOURCE_DIR) + "/examples/apps/" + app;
}

std::string hover_with(const std::string& app, const std::string& duration) {
  return "scenario \"example\"\nduration " + duration + "\ndrone cf1 at (0, 0, 0) m {\n  app \"" +
         example(app) + "\"\n}\nat 1 s: cf1.takeoff(height: 0.6 m, duration: 2 s)\n";
}

// Flies until `ms` and collects the console text that reaches the ground.
struct Flight {
  dsl::Scenario scenario;  // the simulation keeps a reference to it
  std::unique_ptr<Simulation> sim;
  std::string console;
  std::vector<fw::CrtpPacket> appchannel;
  Flight(const std::string& text, int ms) {
    RunOptions o;
    o.on_downlink = [this](dsl::SimTime, int, const fw::CrtpPacket& p) {
      if (p.port() == 0) console.append(reinterpret_cast<const char*>(p.data.data()), p.size);
      if (p.port() == 13 && p.channel() == 2) appchannel.push_back(p);
    };
    scenario = load(text);
    sim = std::make_unique<Simulation>(scenario, o);
    EXPECT_TRUE(sim->ready());
    for (int i = 0; i < ms; ++i) sim->step();
  }
};

TEST(ExampleApps, HelloWorldGreetsEveryTwoSeconds) {
  Flight f(hover_with("hello_world", "8 s"), 7000);
  EXPECT_EQ(*f.sim->firmware(0).log_value("hello.greetings"), 3);
  EXPECT_NE(f.console.find("HELLOWORLD: Waiting for activation ...\n"), std::string::npos);
  EXPECT_NE(f.console.find("HELLOWORLD: Hello World! (3 at 6001 ms)\n"), std::string::npos)
      << f.console;
}

TEST(ExampleApps, ParamsAndLogsFromAppMain) {
  fw::Crazyflie reference{fw::PlatformConfig{}};
  const double zkp = *reference.param("posCtlPid.zKp");
  Flight f(hover_with("params_logs", "5 s"), 4000);
  fw::Crazyflie& cf = f.sim->firmware(0);
  EXPECT_EQ(*cf.log_value("paramlog.gainRaised"), 1);
  EXPECT_NEAR(*cf.param("posCtlPid.zKp"), zkp * 1.25, 1e-4);
  EXPECT_EQ(*cf.log_value("paramlog.estimator"), *cf.param("stabilizer.estimator"));
  EXPECT_NEAR(*cf.log_value("paramlog.height"), *cf.log_value("stateEstimate.z"), 0.1);
  EXPECT_NE(f.console.find("PARAMLOG: airborne at"), std::string::npos)
      << f.console << " z " << *cf.log_value("stateEstimate.z");
}

// A timed `set` reaches a param the app registers (PARAM_ADD), as a drone block's `param`
// line does: the timeline encodes its write against the TOC the loaded app completes
// (lab 7's graded block tells the student's controller a wrong mass this way).
TEST(ExampleApps, ATimedSetWritesAnAppsParam) {
  Flight f(hover_with("oot_controller", "3 s") + "at 2 s: cf1.set \"geo.kpZ\" = 3.5\n", 1900);
  fw::Crazyflie& cf = f.sim->firmware(0);
  EXPECT_TRUE(f.sim->diagnostics().empty()) << f.sim->diagnostics().front().message;
  const double before = *cf.param("geo.kpZ");
  EXPECT_NE(before, 3.5);
  for (int i = 0; i < 200; ++i) f.sim->step();  // 2.1 s: sent at 2 s, over the radio
  EXPECT_FLOAT_EQ(static_cast<float>(*cf.param("geo.kpZ")), 3.5f);
}

TEST(ExampleApps, APersistentParamIsStored) {
  Flight f(hover_with("persistent_param", "1 s"), 500);
  fw::Crazyflie& cf = f.sim->firmware(0);
  EXPECT_EQ(*cf.param("persist.boots"), 1);
  EXPECT_EQ(*cf.param("persist.stored"), 1);
  const auto* stored = cf.stack().storage->fetch(fw::ParamStore::key_for("persist.boots"));
  ASSERT_NE(stored, nullptr);
  ASSERT_EQ(stored->size(), 2u);
  EXPECT_EQ((*stored)[0], 1);
  EXPECT_NE(f.console.find("PERSIST: boot 1, stored"), std::string::npos) << f.console;
}

TEST(ExampleApps, AppChannelEchoAnswersTheSum) {
  Flight f(hover_with("appchannel_echo", "2 s"), 100);
  const float xyz[3] = {1.5f, 2.0f, -0.25f};
  f.sim->firmware(0).receive(fw::CrtpPacket::make(fw::CrtpPort::Platform, 2, xyz, sizeof xyz));
  for (int i = 0; i < 100; ++i) f.sim->step();
  EXPECT_EQ(*f.sim->firmware(0).log_value("appchan.received"), 1);
  ASSERT_EQ(f.appchannel.size(), 1u);
  ASSERT_EQ(f.appchannel[0].size, 4);
  float sum = 0;
  std::memcpy(&sum, f.appchannel[0].data.data(), 4);
  EXPECT_EQ(sum, 3.25f);
}

TEST(ExampleApps, AHighLevelSequenceFromAppMain) {
  const std::string text =
      "scenario \"sequence\"\nduration 14 s\ndrone cf1 at (0, 0, 0) m {\n"
      "  app \"" +
      example("hl_sequence") + "\"\n}\n";
  Flight f(text, 5500);
  EXPECT_GE(*f.sim->firmware(0).log_value("sequence.leg"), 1);
  for (int i = 5500; i < 14000; ++i) f.sim->step();
  EXPECT_EQ(*f.sim->firmware(0).log_value("sequence.leg"), 5);
  EXPECT_NE(f.console.find("SEQUENCE: land\n"), std::string::npos) << f.console;
}

// CONFIG_ESTIMATOR_OOT: the app's estimator is the drone's from boot on, is forced (a
// written stabilizer.estimator still ends up in it, as the Kconfig choice does in
// estimator.c), reads the IMU and the motion-capture poses through estimatorDequeue, and
// its estimate is what the drone flies on: it flies the takeoff as the built-in Kalman
// filter does (the PID holds 0.64 m for a 0.6 m setpoint 2 s after the takeoff on both).
TEST(ExampleApps, AnOutOfTreeEstimatorOnMotionCapture) {
  Flight f(hover_with("oot_estimator", "6 s"), 5000);
  fw::Crazyflie& cf = f.sim->firmware(0);
  EXPECT_STREQ(cf.stack().estimator().name(), "OutOfTree");
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 4);
  // Motion capture at 100 Hz over the radio: about 500 poses in 5 s.
  EXPECT_GT(*cf.log_value("mocapEst.poses"), 450);
  EXPECT_LT(*cf.log_value("mocapEst.innovation"), 0.01);
  Flight kalman(
      "scenario \"kalman\"\nduration 6 s\ndrone cf1 at (0, 0, 0) m { estimator kalman }\n"
      "at 1 s: cf1.takeoff(height: 0.6 m, duration: 2 s)\n",
      5000);
  EXPECT_NEAR(f.sim->world().truth(0).position_m.z(), kalman.sim->world().truth(0).position_m.z(),
              0.005);
  EXPECT_NEAR(*cf.log_value("stateEstimate.z"), f.sim->world().truth(0).position_m.z(), 0.01);
  EXPECT_TRUE(cf.set_param("stabilizer.estimator", 2));
  f.sim->step();
  EXPECT_STREQ(cf.stack().estimator().name(), "OutOfTree");
  EXPECT_EQ(*cf.param("stabilizer.estimator"), 4);
}

}  // namespace
}  // namespace crazysim::rt::apps
