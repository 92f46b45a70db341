// Apps in scenarios: every drone its own copy, tasks on simulated time, faults and misuse
// ending the run with a message that names drone, app, function and line.
#include "runtime/apps/fleet_apps.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "runtime/world/world.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt::apps {
namespace {

using rt::testing::load;

std::string data(const std::string& app) {
  return std::string(CRAZYSIM_SOURCE_DIR) + "/tests/runtime/apps/data/" + app;
}

std::string one_drone(const std::string& app, const std::string& duration = "2 s") {
  return "scenario \"app\"\nduration " + duration + "\ndrone cf1 at (0, 0, 0) m {\n  app \"" +
         data(app) + "\"\n}\n";
}

TEST(FleetApps, EveryDroneHasItsOwnGlobals) {
  const dsl::Scenario s = load(
      "scenario \"two copies\"\nduration 1 s\n"
      "drone cf1 at (0, 0, 0) m { app \"" +
      data("counter") +
      "\" }\n"
      "drone cf2 at (1, 0, 0) m {\n  app \"" +
      data("counter") +
      "\"\n"
      "  param \"counter.step\" = 3\n}\n");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  for (int i = 0; i < 1000; ++i) sim.step();
  fw::Crazyflie& a = sim.firmware(0);
  fw::Crazyflie& b = sim.firmware(1);
  // appMain starts after the first tick (tick 1) and wakes every 10 ms of simulated time:
  // at ticks 11, 21, ... 991 in the first 1000 ticks, on both drones.
  EXPECT_EQ(*a.log_value("counter.wakeups"), 99);
  EXPECT_EQ(*b.log_value("counter.wakeups"), 99);
  EXPECT_EQ(*a.log_value("counter.lastTick"), 991);
  EXPECT_EQ(*a.log_value("counter.total"), 99);   // step 1
  EXPECT_EQ(*b.log_value("counter.total"), 297);  // step 3, on cf2 only
  EXPECT_EQ(*a.log_value("counter.callbacks"), 0);
  EXPECT_EQ(*b.log_value("counter.callbacks"), 1);  // PARAM_ADD_WITH_CALLBACK ran once
  // Written by the scenario, the app's param is in the drone's TOC like a firmware one.
  EXPECT_EQ(*b.param("counter.step"), 3);
  EXPECT_TRUE(b.set_param("counter.step", 5));
  EXPECT_EQ(*b.log_value("counter.callbacks"), 2);
}

// An out-of-tree controller can call every built-in controller through its C entry points
// (controllerPid, controllerMellingerFirmware, controllerINDI, controllerBrescianini,
// controllerLeeFirmware): wrapped, each flies the takeoff exactly as when the drone block
// selects it (`controller pid`, ...), to the micrometre.
TEST(FleetApps, AnAppFliesEachBuiltInControllerThroughItsCEntryPoints) {
  const char* names[] = {"pid", "mellinger", "indi", "brescianini", "lee"};
  std::string wrapped = "scenario \"wrapped\"\nduration 6 s\n";
  std::string direct = "scenario \"direct\"\nduration 6 s\n";
  for (int k = 1; k <= 5; ++k) {
    const std::string at = " at (" + std::to_string(k) + ", 0, 0) m {\n";
    wrapped += "drone cf" + std::to_string(k) + at + "  app \"" + data("wrap_builtin") +
               "\"\n  param \"wrap.which\" = " + std::to_string(k) + "\n}\n";
    direct += "drone cf" + std::to_string(k) + at + "  controller " + names[k - 1] + "\n}\n";
  }
  const std::string plan =
      "at 1 s: [cf1, cf2, cf3, cf4, cf5].takeoff(height: 1 m, duration: 2 s)\n";
  const dsl::Scenario sw = load(wrapped + plan), sd = load(direct + plan);
  Simulation a(sw, RunOptions{}), b(sd, RunOptions{});
  ASSERT_TRUE(a.ready());
  ASSERT_TRUE(b.ready());
  for (int i = 0; i < 6000; ++i) {
    a.step();
    b.step();
  }
  for (int k = 0; k < 5; ++k) {
    fw::Crazyflie& cf = a.firmware(k);
    EXPECT_EQ(*cf.param("stabilizer.controller"), 6) << names[k];
    EXPECT_GT(*cf.log_value("wrap.calls"), 5000) << names[k];
    const double z = a.world().truth(k).position_m.z();
    EXPECT_NEAR(z, 1.0, 0.1) << names[k];
    EXPECT_NEAR(z, b.world().truth(k).position_m.z(), 1e-6) << names[k];
  }
}

TEST(FleetApps, ACrashingControllerEndsTheRunNamingWhere) {
  try {
    run_scenario(load(one_drone("crash_controller")), RunOptions{});
    FAIL() << "the run went on";
  } catch (const AppFault& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("drone cf1"), std::string::npos) << what;
    EXPECT_NE(what.find("crash_controller"), std::string::npos) << what;
    EXPECT_NE(what.find("segmentation fault"), std::string::npos) << what;
    EXPECT_NE(what.find("in controllerOutOfTree"), std::string::npos) << what;
    EXPECT_NE(what.find("crash.c:16"), std::string::npos) << what;
    EXPECT_NE(what.find("at 0.50"), std::string::npos) << what;
    EXPECT_EQ(e.app.where.line, 4);
  }
}

TEST(FleetApps, ATaskThatNeverYieldsIsStopped) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_scenario(load(one_drone("runaway_task")), RunOptions{});
    FAIL() << "the run went on";
  } catch (const AppFault& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("runaway"), std::string::npos) << what;
    EXPECT_NE(what.find("in appMain"), std::string::npos) << what;
    EXPECT_NE(what.find("runaway.c:10"), std::string::npos) << what;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(wall_s, kRunawayLimit_s + 20);  // stopped, not hung
}

TEST(FleetApps, AnAbortIsAFault) {
  try {
    run_scenario(load(one_drone("abort_task")), RunOptions{});
    FAIL() << "the run went on";
  } catch (const AppFault& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("abort"), std::string::npos) << what;
    EXPECT_NE(what.find("in appMain"), std::string::npos) << what;
    EXPECT_NE(what.find("aborting.c"), std::string::npos) << what;
  }
}

// The app's ways out of a program stop that drone, not the process: a flight event naming
// the drone, the app, the call, where and when; the motors stop for good; the run goes on
// to its end and the other drones fly on.
const Event* find_event(const RunResult& r, const std::string& kind) {
  for (const auto& e : r.events)
    if (e.kind == kind) return &e;
  return nullptr;
}

std::string two_drones(const std::string& app) {
  return "scenario \"app stops\"\nduration 3 s\n"
         "drone cf1 at (0, 0, 0) m {\n  app \"" +
         data(app) +
         "\"\n}\n"
         "drone cf2 at (1, 0, 0) m\n"
         "at 0.5 s: cf1.takeoff(height: 0.6 m, duration: 1 s)\n"
         "at 0.5 s: cf2.takeoff(height: 0.6 m, duration: 1 s)\n"
         "expect altitude(cf1) >= 0.4 m during 2.5 s .. 3 s\n"
         "expect altitude(cf2) >= 0.4 m during 2.5 s .. 3 s\n";
}

TEST(FleetApps, ExitFromATaskIsAFlightEventOfThatDrone) {
  RunResult r;
  ASSERT_NO_THROW(r = run_scenario(load(two_drones("exit_task")), RunOptions{}));
  EXPECT_NEAR(r.sim_time_s, 3.0, 1e-6);
  const Event* e = find_event(r, "app_exit");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->drone, "cf1");
  EXPECT_NEAR(e->time_s, 0.3, 0.01);
  EXPECT_NE(e->detail.find("drone cf1"), std::string::npos) << e->detail;
  EXPECT_NE(e->detail.find("exit_task"), std::string::npos) << e->detail;
  EXPECT_NE(e->detail.find("called exit(0)"), std::string::npos) << e->detail;
  EXPECT_NE(e->detail.find("in finisher"), std::string::npos) << e->detail;
  EXPECT_NE(e->detail.find("exiting.c:11"), std::string::npos) << e->detail;
  EXPECT_NE(e->detail.find("motors stopped"), std::string::npos) << e->detail;
  // The verdict comes from the expectations: cf1 never flew, cf2 did.
  ASSERT_EQ(r.expectations.size(), 2u);
  EXPECT_EQ(r.expectations[0].verdict, Verdict::Fail);
  EXPECT_EQ(r.expectations[1].verdict, Verdict::Pass);
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

TEST(FleetApps, QuickExitFromCppIsAFlightEvent) {
  RunResult r;
  ASSERT_NO_THROW(r = run_scenario(load(two_drones("quick_exit_cpp")), RunOptions{}));
  const Event* e = find_event(r, "app_exit");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->detail.find("called quick_exit(3)"), std::string::npos) << e->detail;
  EXPECT_NE(e->detail.find("in appMain"), std::string::npos) << e->detail;
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

TEST(FleetApps, AFailedAllocationIsReportedAsOneNotAsASegfault) {
  RunResult r;
  ASSERT_NO_THROW(r = run_scenario(load(two_drones("huge_malloc")), RunOptions{}));
  const Event* e = find_event(r, "app_malloc_failed");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->detail.find("allocation failure: malloc of 1099511627776 bytes"), std::string::npos)
      << e->detail;
  EXPECT_NE(e->detail.find("hungry.c:12"), std::string::npos) << e->detail;
  EXPECT_EQ(e->detail.find("segmentation"), std::string::npos) << e->detail;
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

TEST(FleetApps, DelayingTheStabilizerIsAnError) {
  try {
    run_scenario(load(one_drone("delay_in_controller")), RunOptions{});
    FAIL() << "the run went on";
  } catch (const AppFault& e) {
    EXPECT_NE(std::string(e.what()).find("vTaskDelay called outside a task"), std::string::npos)
        << e.what();
  }
}

TEST(FleetApps, ACompileErrorIsADiagnosticAtTheAppLine) {
  const dsl::Scenario s = load(one_drone("bad_syntax"));
  Simulation sim(s, RunOptions{});
  EXPECT_FALSE(sim.ready());
  ASSERT_FALSE(sim.diagnostics().empty());
  const dsl::Diagnostic& d = sim.diagnostics().front();
  EXPECT_EQ(d.where.line, 4);
  EXPECT_NE(d.message.find("does not build: src/bad.c:5:"), std::string::npos) << d.message;
}

// A timed `set` of the app's own param is not a second error when the app does not build:
// the compiler's error is the one to read.
TEST(FleetApps, ATimedSetOfAnAppThatDoesNotBuildIsNotASecondError) {
  const dsl::Scenario s = load(one_drone("bad_syntax") + "at 1 s: cf1.set \"bad.gain\" = 2\n");
  Simulation sim(s, RunOptions{});
  EXPECT_FALSE(sim.ready());
  ASSERT_EQ(sim.diagnostics().size(), 1u) << sim.diagnostics().back().message;
  EXPECT_NE(sim.diagnostics().front().message.find("does not build"), std::string::npos);
}

TEST(FleetApps, AFunctionOutsideTheSdkIsADiagnostic) {
  const dsl::Scenario s = load(one_drone("undefined_symbol"));
  Simulation sim(s, RunOptions{});
  EXPECT_FALSE(sim.ready());
  ASSERT_FALSE(sim.diagnostics().empty());
  EXPECT_NE(sim.diagnostics().front().message.find("ledseqRun"), std::string::npos)
      << sim.diagnostics().front().message;
}

// FreeRTOS queues and semaphores between a drone's tasks, on simulated time: 20 numbers
// through a queue of 4 (the producer blocks when it is full), a binary semaphore, a full
// queue refusing, a receive timing out after its 30 ticks, a mutex taken once.
TEST(FleetApps, QueuesAndSemaphoresBetweenTasks) {
  const dsl::Scenario s = load(one_drone("queues", "1 s"));
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  for (int i = 0; i < 500; ++i) sim.step();
  fw::Crazyflie& cf = sim.firmware(0);
  EXPECT_EQ(*cf.log_value("queues.sum"), 210);
  EXPECT_EQ(*cf.log_value("queues.received"), 20);
  // 20 sends 5 ms apart from tick 2 on; the semaphore wakes appMain a tick after the last.
  EXPECT_NEAR(*cf.log_value("queues.doneAt"), 103, 3);
  EXPECT_EQ(*cf.log_value("queues.fullRefused"), 1);
  EXPECT_EQ(*cf.log_value("queues.timeoutTicks"), 30);
  EXPECT_EQ(*cf.log_value("queues.mutexOk"), 1);
}

// The rest of the FreeRTOS API apps use (tests/runtime/apps/data/rtos/src/rtos.c): the
// firmware's STATIC_MEM_* macros, software timers (a periodic one without drift, a
// one-shot one deleting itself, callbacks in the timer service task), event groups (one set
// releases two waiters before the bit is cleared, a three-task rendezvous, a timed-out
// wait), a recursive mutex, task names, handles and stack use.
TEST(FleetApps, TimersEventGroupsAndStaticAllocation) {
  const dsl::Scenario s = load(one_drone("rtos", "1 s"));
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  for (int i = 0; i < 400; ++i) sim.step();
  fw::Crazyflie& cf = sim.firmware(0);
  auto log = [&](const char* name) { return *cf.log_value(std::string("rtos.") + name); };
  EXPECT_EQ(log("queueSum"), 55);
  EXPECT_EQ(log("handleOk"), 1);
  EXPECT_EQ(log("periodicFires"), 10);  // stopped by its 10th call
  EXPECT_EQ(log("periodicFirst"), 10);
  EXPECT_EQ(log("periodicLast"), 100);  // reloaded from its expiry: no drift
  EXPECT_EQ(log("oneShotFires"), 1);
  EXPECT_EQ(log("oneShotAt"), 25);
  EXPECT_EQ(log("oneShotIdOk"), 1);
  EXPECT_EQ(log("serviceNameOk"), 1);
  EXPECT_EQ(log("released"), 2);  // both waiters, though each clears the bit
  EXPECT_EQ(log("goCleared"), 1);
  EXPECT_EQ(log("syncDone"), 3);
  EXPECT_EQ(log("syncValue"), 0xe);  // the three tasks' bits, before the last one cleared them
  EXPECT_EQ(log("timeoutTicks"), 30);
  EXPECT_EQ(log("timeoutValue"), 0);
  EXPECT_EQ(log("recursiveOk"), 1);
  // appMain has used under 1 KiB of its 256 KiB stack (64 Ki words of 4 bytes), counted in
  // whole KiB.
  EXPECT_EQ(log("stackWords"), 65536 - 256);
}

// The worker pool lets any thread claim a partition, so a drone's app tasks (coroutines
// blocked in vTaskDelay, queues, event groups) may resume on another thread than the one
// they left. Eight drones (two partitions) on two threads must end exactly as on one.
TEST(FleetApps, TasksResumedOnAnotherThreadEndAsOnOne) {
  const dsl::Scenario s = load(
      "scenario \"eight apps\"\nduration 1 s\nfleet cf = line(count: 8, "
      "spacing: 1 m) {\n  app \"" +
      data("rtos") + "\"\n}\n");
  auto fly = [&](int threads) {
    RunOptions o;
    o.threads = threads;
    Simulation sim(s, o);
    EXPECT_TRUE(sim.ready());
    for (int i = 0; i < 400; ++i) sim.step();
    std::vector<double> out;
    for (int d = 0; d < 8; ++d) {
      fw::Crazyflie& cf = sim.firmware(d);
      for (const char* name : {"rtos.queueSum", "rtos.periodicLast", "rtos.syncValue",
                               "rtos.released", "rtos.recursiveOk", "rtos.stackWords"})
        out.push_back(*cf.log_value(name));
    }
    return out;
  };
  const std::vector<double> one = fly(1);
  EXPECT_EQ(one[0], 55);
  EXPECT_EQ(one[2], 0xe);
  for (int round = 0; round < 3; ++round) EXPECT_EQ(fly(2), one) << "round " << round;
}

// LOG_ADD_BY_FUNCTION: the function runs after every tick; the TOC serves what it returned.
TEST(FleetApps, LogVariablesComputedByFunctions) {
  const dsl::Scenario s = load(one_drone("by_function", "1 s"));
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  for (int i = 0; i < 10; ++i) sim.step();
  fw::Crazyflie& cf = sim.firmware(0);
  EXPECT_EQ(*cf.log_value("byfn.tick"), cf.stack().tick_count());
  EXPECT_FLOAT_EQ(static_cast<float>(*cf.log_value("byfn.twice")), 3.0f);
  ASSERT_TRUE(cf.set_param("byfn.gain", 2.25));
  sim.step();
  EXPECT_FLOAT_EQ(static_cast<float>(*cf.log_value("byfn.twice")), 4.5f);
}

// One error per cause: a param of an app that failed to load is not reported as missing too.
TEST(FleetApps, AnAppThatFailsToLoadIsItsOnlyError) {
  const dsl::Scenario s =
      load("scenario \"one error\"\nduration 1 s\ndrone cf1 at (0, 0, 0) m {\n  app \"" +
           data("undefined_symbol") + "\"\n  param \"mine.gain\" = 2\n}\n");
  Simulation sim(s, RunOptions{});
  EXPECT_FALSE(sim.ready());
  ASSERT_EQ(sim.diagnostics().size(), 1u);
  EXPECT_NE(sim.diagnostics().front().message.find("ledseqRun"), std::string::npos);
}

}  // namespace
}  // namespace crazysim::rt::apps
