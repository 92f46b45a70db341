#include "runtime/sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <stdexcept>
#include <tuple>

#include "firmware/crazyflie.h"
#include "firmware/param_store.h"
#include "firmware/stack.h"
#include "runtime/world/world.h"
#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

using testing::at_time;
using testing::fly;

constexpr const char* kUpAcrossDown = R"(
scenario "one drone, up, across and down"
duration 12 s
seed 3
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
at 5 s: cf1.go_to(position: (0.5, 0, 1) m, duration: 2 s)
at 9 s: cf1.land(duration: 2 s)
expect altitude(cf1) <= 1.2 m
expect altitude(cf1) >= 0.97 m during 5 s .. 9 s
expect eventually altitude(cf1) >= 0.95 m by 4 s
expect eventually landed(cf1) by 12 s
)";

TEST(Simulation, FliesUpAcrossAndDown) {
  RunResult r = fly(kUpAcrossDown);
  ASSERT_EQ(r.traces.size(), 1u);
  const DroneTrace& tr = r.traces[0];
  // On the ground before takeoff.
  EXPECT_LT(tr.z_m[at_time(tr, 0.9)], 0.05);
  // At 1 m after the takeoff (the real PID cascade overshoots a few cm: its integrators
  // wind up while thrustBase is below hover thrust), over the start point.
  std::size_t k = at_time(tr, 4.5);
  EXPECT_NEAR(tr.z_m[k], 1.0, 0.1);
  EXPECT_NEAR(tr.x_m[k], 0.0, 0.02);
  EXPECT_NEAR(tr.y_m[k], 0.0, 0.02);
  // Across during the go_to: moving forward behind the plan (the position loop has no
  // velocity feed-forward, as on the real firmware), arrived by 8.5 s.
  const double x6 = tr.x_m[at_time(tr, 6.0)], x65 = tr.x_m[at_time(tr, 6.5)],
               x7 = tr.x_m[at_time(tr, 7.0)];
  EXPECT_LT(0.01, x6);
  EXPECT_LT(x6 + 0.05, x65);
  EXPECT_LT(x65 + 0.05, x7);
  k = at_time(tr, 8.5);
  EXPECT_NEAR(tr.x_m[k], 0.5, 0.03);
  EXPECT_NEAR(tr.y_m[k], 0.0, 0.03);
  EXPECT_NEAR(tr.z_m[k], 1.0, 0.1);
  // Down again at the end, where it landed.
  k = at_time(tr, 11.9);
  EXPECT_LT(tr.z_m[k], 0.05);
  EXPECT_NEAR(tr.x_m[k], 0.5, 0.08);
  // And the verdicts of the scenario's own expectations.
  ASSERT_EQ(r.expectations.size(), 4u);
  for (const auto& e : r.expectations) EXPECT_EQ(e.verdict, Verdict::Pass) << e.text;
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_TRUE(r.events.empty());
}

TEST(Simulation, AnExpectationThatCannotHoldFails) {
  RunResult r = fly(R"(
scenario "too low a ceiling"
duration 5 s
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
expect altitude(cf1) <= 0.5 m
)");
  ASSERT_EQ(r.expectations.size(), 1u);
  EXPECT_EQ(r.expectations[0].verdict, Verdict::Fail);
  ASSERT_TRUE(r.expectations[0].margin);
  EXPECT_NEAR(*r.expectations[0].margin, -0.5, 0.1);  // flew to 1 m, a few cm over
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

// Nothing judged is not a pass: a run without expectations is Empty; errors still win.
TEST(Simulation, ARunWithoutExpectationsIsEmpty) {
  RunResult r = fly(R"(
scenario "nothing expected"
duration 1 s
drone cf1 at (0, 0, 0) m
)");
  EXPECT_TRUE(r.expectations.empty());
  EXPECT_EQ(r.verdict, Verdict::Empty);
}

// Without a follow, tracking_error is the distance to the high-level commander's setpoint:
// a go_to is judged against its plan. The PID (no velocity feed-forward, position gain 2)
// lags a 0.5 m go_to in 2 s by tens of cm at mid-flight, then settles within centimetres.
TEST(Simulation, TrackingErrorFollowsTheHighLevelPlan) {
  RunResult r = fly(R"(
scenario "go_to tracking"
duration 9 s
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
at 5 s: cf1.go_to(position: (0.5, 0, 1) m, duration: 2 s)
expect lag: max tracking_error(cf1) <= 0.5 m during 5 s .. 7 s
expect settled: tracking_error(cf1) <= 0.05 m during 8 s .. 9 s
)");
  ASSERT_EQ(r.expectations.size(), 2u);
  for (const auto& e : r.expectations) {
    EXPECT_EQ(e.verdict, Verdict::Pass) << e.name;
    ASSERT_TRUE(e.margin) << e.name << ": " << e.note;
  }
  const double max_lag = 0.5 - *r.expectations[0].margin;
  EXPECT_GT(max_lag, 0.1);  // a real lag, not a copy of the position
  EXPECT_LT(max_lag, 0.4);
}

TEST(Simulation, SameResultWhateverTheThreadCount) {
  RunResult a = fly(kUpAcrossDown, 1);
  RunResult b = fly(kUpAcrossDown, 2);
  ASSERT_EQ(a.traces.size(), b.traces.size());
  EXPECT_EQ(a.traces[0].x_m, b.traces[0].x_m);
  EXPECT_EQ(a.traces[0].z_m, b.traces[0].z_m);
  for (std::size_t i = 0; i < a.expectations.size(); ++i)
    EXPECT_EQ(a.expectations[i].margin, b.expectations[i].margin);
}

// A simulation owns or shares its scenario: one built from a temporary, or from a
// scenario destroyed (overwritten) right after, flies exactly as run_scenario does.
TEST(Simulation, OwnsItsScenarioATemporaryOrADestroyedOneFliesTheSame) {
  const RunResult reference = fly(kUpAcrossDown);
  auto fly_to_end = [](Simulation& sim) {
    while (sim.step()) {
    }
    return sim.result();
  };
  Simulation from_temporary(testing::load(kUpAcrossDown), RunOptions{});
  auto kept = std::make_unique<dsl::Scenario>(testing::load(kUpAcrossDown));
  Simulation from_copy(*kept, RunOptions{});
  *kept = testing::load("scenario \"other\"\nduration 1 s\ndrone cf9 at (5, 5, 0) m\n");
  kept.reset();
  Simulation shared(std::make_shared<const dsl::Scenario>(testing::load(kUpAcrossDown)),
                    RunOptions{});
  for (Simulation* sim : {&from_temporary, &from_copy, &shared}) {
    const RunResult r = fly_to_end(*sim);
    EXPECT_EQ(r.title, reference.title);
    ASSERT_EQ(r.traces.size(), 1u);
    EXPECT_EQ(r.traces[0].name, "cf1");
    EXPECT_EQ(r.traces[0].z_m, reference.traces[0].z_m);
    ASSERT_EQ(r.expectations.size(), reference.expectations.size());
    for (std::size_t i = 0; i < r.expectations.size(); ++i)
      EXPECT_EQ(r.expectations[i].margin, reference.expectations[i].margin);
  }
  EXPECT_THROW(Simulation(std::shared_ptr<const dsl::Scenario>(), RunOptions{}),
               std::invalid_argument);
}

// Every controller of the language boots as the value a client would write.
TEST(Simulation, DroneBlockControllersBootTheirStabilizerControllerValue) {
  dsl::Scenario s = testing::load(R"(
scenario "controllers"
duration 0.1 s
drone a at (0, 0, 0) m { controller pid }
drone b at (1, 0, 0) m { controller mellinger }
drone c at (2, 0, 0) m { controller indi }
drone d at (3, 0, 0) m { controller brescianini }
drone e at (4, 0, 0) m { controller lee }
)");
  Simulation sim(s, RunOptions{});
  const char* names[] = {"PID", "Mellinger", "INDI", "Brescianini", "Lee"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(*sim.firmware(i).param("stabilizer.controller"), i + 1);
    sim.firmware(i).tick(fw::SensorInput{});  // the switch takes effect at the next tick
    EXPECT_STREQ(sim.firmware(i).stack().controller().name(), names[i]);
  }
}

// `stored` preloads the drone's persistent storage: the value is live and stored (its
// stored state reads back from the storage, a reboot keeps it); only persistent params.
TEST(Simulation, StoredParamsPreloadThePersistentStorage) {
  dsl::Scenario s = testing::load(R"(
scenario "stored"
duration 0.1 s
drone cf1 at (0, 0, 0) m {
  stored "pm.lowVoltage" = 3.4
  param "pm.criticalLowVoltage" = 3.1
}
)");
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  fw::Crazyflie& cf = sim.firmware(0);
  EXPECT_NEAR(*cf.param("pm.lowVoltage"), 3.4, 1e-6);
  EXPECT_NEAR(*cf.param("pm.criticalLowVoltage"), 3.1, 1e-6);
  const fw::ParamStore& store = *cf.stack().storage;
  const auto* low = store.fetch(fw::ParamStore::key_for("pm.lowVoltage"));
  ASSERT_NE(low, nullptr);
  float v = 0;
  ASSERT_EQ(low->size(), sizeof v);
  std::memcpy(&v, low->data(), sizeof v);
  EXPECT_FLOAT_EQ(v, 3.4f);
  // `param` sets for this flight only.
  EXPECT_EQ(store.fetch(fw::ParamStore::key_for("pm.criticalLowVoltage")), nullptr);
  // A drone booted on the same storage (a reboot within the run) starts from the stored value.
  fw::PlatformConfig again;
  again.storage = cf.stack().storage;
  fw::Crazyflie rebooted{again};
  EXPECT_NEAR(*rebooted.param("pm.lowVoltage"), 3.4, 1e-6);
}

TEST(Simulation, StoringAParamThatIsNotPersistentIsALocatedError) {
  dsl::Scenario s = testing::load(R"(
scenario "stored"
duration 0.1 s
drone cf1 at (0, 0, 0) m {
  stored "stabilizer.controller" = 2
}
)");
  Simulation sim(s, RunOptions{});
  EXPECT_FALSE(sim.ready());
  ASSERT_EQ(sim.diagnostics().size(), 1u);
  EXPECT_EQ(sim.diagnostics()[0].where.line, 5);
  EXPECT_NE(sim.diagnostics()[0].message.find("not a persistent param"), std::string::npos)
      << sim.diagnostics()[0].message;
}

// A value no client could write (cflib refuses it) is a located error, in a block or a `set`:
// not a silently saturated or wrapped param that flies another controller than written.
TEST(Simulation, AParamValueTheTypeCannotHoldIsALocatedError) {
  dsl::Scenario s = testing::load(R"(
scenario "values"
duration 3 s
drone cf1 at (0, 0, 0) m {
  param "stabilizer.controller" = 300
  param "ring.effect" = 2.5
  param "posCtlPid.xKp" = 1e40
  param "posCtlPid.yKp" = 2.5
}
at 1 s: cf1.set "stabilizer.controller" = -1
)");
  Simulation sim(s, RunOptions{});
  EXPECT_FALSE(sim.ready());
  ASSERT_EQ(sim.diagnostics().size(), 4u);
  EXPECT_EQ(sim.diagnostics()[0].where.line, 5);
  EXPECT_EQ(sim.diagnostics()[0].message,
            "`stabilizer.controller`: 300 does not fit a uint8_t (0 .. 255)");
  EXPECT_EQ(sim.diagnostics()[1].message,
            "`ring.effect`: 2.5 is not a whole number, and the param is a uint8_t");
  EXPECT_EQ(sim.diagnostics()[2].message, "`posCtlPid.xKp`: 1e+40 does not fit a float");
  EXPECT_EQ(sim.diagnostics()[3].where.line, 10);
  EXPECT_EQ(sim.diagnostics()[3].message,
            "`stabilizer.controller`: -1 does not fit a uint8_t (0 .. 255)");
}

// A run with errors judges nothing: its expectations are errors with no margin, not the
// verdicts of the one observation before the flight was refused (docs/verification.md).
TEST(Simulation, ARunWithErrorsJudgesNoExpectation) {
  dsl::Scenario s = testing::load(R"(
scenario "refused"
duration 3 s
drone cf1 at (0, 0, 0) m {
  param "posCtlPid.xkp" = 2.5
}
expect altitude(cf1) <= 3 m
expect eventually altitude(cf1) >= 0.5 m
)");
  const RunResult r = run_scenario(s, RunOptions{});
  EXPECT_EQ(r.verdict, Verdict::Error);
  ASSERT_EQ(r.expectations.size(), 2u);
  for (const auto& e : r.expectations) {
    EXPECT_EQ(e.verdict, Verdict::Error) << e.text;
    EXPECT_FALSE(e.margin) << e.text;
    EXPECT_FALSE(e.worst_time_s) << e.text;
    EXPECT_TRUE(e.worst_drones.empty()) << e.text;
    EXPECT_EQ(e.note, "not judged: the run had errors");
  }
}

// A misspelt param (in a block or a `set`) names the closest real one; a read-only one says so.
TEST(Simulation, AMisspeltParamNamesTheClosestRealOne) {
  dsl::Scenario s = testing::load(R"(
scenario "typos"
duration 3 s
drone cf1 at (0, 0, 0) m {
  param "posCtlPid.xkp" = 2.5
  param "deck.bcACS37800" = 1
}
at 1 s: cf1.set "ring.efect" = 3
)");
  Simulation sim(s, RunOptions{});
  EXPECT_FALSE(sim.ready());
  ASSERT_EQ(sim.diagnostics().size(), 3u);
  EXPECT_EQ(sim.diagnostics()[0].message, "the firmware has no writable param `posCtlPid.xkp`");
  EXPECT_EQ(sim.diagnostics()[0].help,
            "the closest is `posCtlPid.xKp`; `crazysim firmware params` lists every param");
  EXPECT_EQ(sim.diagnostics()[1].help,
            "`deck.bcACS37800` is read-only; `crazysim firmware params` lists every param");
  EXPECT_EQ(sim.diagnostics()[2].where.line, 8);
  EXPECT_EQ(sim.diagnostics()[2].help.rfind("the closest is `ring.effect`; ", 0), 0u)
      << sim.diagnostics()[2].help;
}

TEST(Simulation, DroneBlocksChooseControllerAndEstimator) {
  dsl::Scenario s = testing::load(R"(
scenario "settings"
duration 0.1 s
drone a at (0, 0, 0) m { controller mellinger }
drone b at (1, 0, 0) m { estimator complementary }
drone c at (2, 0, 0) m { estimator kalman }
)");
  Simulation sim(s, RunOptions{});
  EXPECT_DOUBLE_EQ(*sim.firmware(0).param("stabilizer.controller"), 2);
  // Motion capture (the default positioning) flies Kalman unless the block says otherwise;
  // `estimator kalman` is honored without a warning.
  EXPECT_DOUBLE_EQ(*sim.firmware(0).param("stabilizer.estimator"), 2);
  EXPECT_DOUBLE_EQ(*sim.firmware(1).param("stabilizer.estimator"), 1);
  EXPECT_DOUBLE_EQ(*sim.firmware(2).param("stabilizer.estimator"), 2);
  EXPECT_STREQ(sim.firmware(0).stack().estimator().name(), "Kalman");
  EXPECT_STREQ(sim.firmware(1).stack().estimator().name(), "Complementary");
  EXPECT_STREQ(sim.firmware(2).stack().estimator().name(), "Kalman");
  EXPECT_TRUE(sim.diagnostics().empty());
  EXPECT_TRUE(sim.ready());
}

// 300 drones, mocap sent as packed broadcasts on radios of 16, and one radio whose drones
// are far apart in the fleet (0..7 and 256..263, whose indices & 0xFF repeat): every
// drone's firmware ends up with its own position, never another drone's frame.
TEST(Simulation, ThreeHundredDronesEachGetTheirOwnMocapPosition) {
  dsl::Scenario s = testing::load(R"(
scenario "ids unique per radio"
duration 0.2 s
seed 4
radio { drones_per_radio 16 }
radio pair { drones_per_radio 16 }
fleet a = line(count: 8, spacing: 0.5 m) { radio pair }
fleet b = grid(rows: 8, cols: 31, spacing: 0.5 m, origin: (0, 1, 0) m)
fleet c = line(count: 8, spacing: 0.5 m, origin: (0, 6, 0) m) { radio pair }
fleet d = grid(rows: 4, cols: 9, spacing: 0.5 m, origin: (0, 8, 0) m)
)");
  ASSERT_EQ(s.drones.size(), 300u);
  Simulation sim(s, RunOptions{});
  ASSERT_TRUE(sim.ready());
  while (sim.step()) {
  }
  std::set<std::tuple<int, int, int>> distinct_mm;
  for (int i = 0; i < 300; ++i) {
    const auto& truth = sim.world().truth(i).position_m;
    fw::Crazyflie& cf = sim.firmware(i);
    const double x = *cf.log_value("locSrv.x"), y = *cf.log_value("locSrv.y"),
                 z = *cf.log_value("locSrv.z");
    // Its own frame: the true position up to 0.5 mm noise and mm rounding.
    EXPECT_NEAR(x, truth.x(), 0.004) << s.drones[i].name;
    EXPECT_NEAR(y, truth.y(), 0.004) << s.drones[i].name;
    EXPECT_NEAR(z, truth.z(), 0.004) << s.drones[i].name;
    distinct_mm.insert({int(std::lround(x * 100)), int(std::lround(y * 100)), 0});
  }
  EXPECT_EQ(distinct_mm.size(), 300u);  // no two drones were fed the same frame
}

// The counters a run reports are the radio's own, and honest: with loss p per attempt and
// r retries, a unicast packet (motion capture to a drone alone on its radio) is retried
// p + p^2 + ... + p^r times on average and lost with probability p^(r+1); a broadcast
// (packed motion capture to the drones sharing a radio) is never retried and lost with
// probability p. Bounds are 4 standard deviations.
TEST(Simulation, RadioCountersMatchTheLossProfile) {
  RunResult r = fly(R"(
scenario "lossy counters"
duration 10 s
seed 5
radio {
  loss 30 %
  retries 2
  latency 2 ms
}
radio solo {
  loss 30 %
  retries 2
  latency 2 ms
  drones_per_radio 1
}
fleet u = line(count: 4, spacing: 0.5 m) { radio solo }
fleet b = line(count: 4, spacing: 0.5 m, origin: (0, 2, 0) m)
)");
  ASSERT_EQ(r.radio.size(), 8u);
  LinkStats unicast, broadcast;
  std::set<int> radios;
  for (int i = 0; i < 8; ++i) {
    const RadioStats& s = r.radio[i];
    EXPECT_EQ(s.drone, (i < 4 ? "u" : "b") + std::to_string(i % 4 + 1));
    radios.insert(s.radio);
    LinkStats& total = i < 4 ? unicast : broadcast;
    total.sent += s.uplink.sent;
    total.delivered += s.uplink.delivered;
    total.retried += s.uplink.retried;
    total.lost += s.uplink.lost;
    std::uint64_t in_histogram = 0;
    for (auto c : s.uplink.latency_histogram_ms) in_histogram += c;
    EXPECT_EQ(in_histogram, s.uplink.delivered);
    // Nothing is still in flight 2 ms before the end but the last frames.
    EXPECT_LE(s.uplink.sent - s.uplink.delivered - s.uplink.lost, 4u);
    // The downlink is counted too (nothing asks the drones for data here).
    EXPECT_EQ(s.downlink.delivered + s.downlink.lost, s.downlink.sent);
    if (i < 4) {
      // 2 ms, 2.5 ms (one retry of 0.5 ms) or 3 ms (two): buckets 2 and 3 only.
      const auto& h = s.uplink.latency_histogram_ms;
      ASSERT_EQ(h.size(), 4u);
      EXPECT_EQ(h[0] + h[1], 0u);
      EXPECT_NEAR(double(h[3]) / s.uplink.delivered, 0.09 * 0.7 / (1 - 0.027), 0.025);
    }
  }
  EXPECT_EQ(radios.size(), 5u);  // four solo radios and one shared
  // Unicast: about 1000 frames per drone.
  const double n = double(unicast.sent);
  EXPECT_NEAR(n, 4000, 8);
  EXPECT_NEAR(unicast.retried / n, 0.39, 4 * std::sqrt(0.418 / n));
  EXPECT_NEAR(unicast.lost / n, 0.027, 4 * std::sqrt(0.027 * 0.973 / n));
  // Broadcast: two EXT_POSE_PACKED packets a frame reach each of the 4 drones.
  const double m = double(broadcast.sent);
  EXPECT_NEAR(m, 8000, 16);
  EXPECT_EQ(broadcast.retried, 0u);
  EXPECT_NEAR(broadcast.lost / m, 0.3, 4 * std::sqrt(0.21 / m));
  std::printf("unicast: %.0f sent, %.3f retries a packet, %.4f lost; broadcast: %.0f, %.4f lost\n",
              n, unicast.retried / n, unicast.lost / n, m, broadcast.lost / m);
}

}  // namespace
}  // namespace crazysim::rt
