// The world with the firmware in the loop (through the simulation's lock-step loop):
// downwash felt by a flying drone, collisions and obstacle hits reported at the tick
// they happen, and the same report whatever the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "runtime/sim/simulation.h"
#include "runtime/world/contact.h"
#include "runtime/world/world.h"

namespace crazysim::rt {
namespace {

dsl::Scenario fleet(const std::vector<dsl::Vec3>& at, double duration_s) {
  dsl::Scenario s;
  s.file = "<test>";
  s.duration = dsl::seconds_to_time(duration_s);
  s.seed = 7;
  s.radios.emplace_back();
  for (std::size_t i = 0; i < at.size(); ++i) {
    dsl::DroneSpec d;
    d.name = "cf" + std::to_string(i + 1);
    d.position_m = at[i];
    s.drones.push_back(d);
  }
  return s;
}

void command(dsl::Scenario& s, double t_s, int drone, dsl::CommandBody body) {
  dsl::Command c;
  c.time = dsl::seconds_to_time(t_s);
  c.targets = {drone};
  c.body = std::move(body);
  s.timeline.push_back(std::move(c));
}

dsl::GoTo go_to(double x, double y, double z, double duration_s) {
  dsl::GoTo g;
  g.position_m = {x, y, z};
  g.duration_s = duration_s;
  return g;
}

// Drone 0's mean altitude before the other one arrives (3..4 s) less its mean while the
// other one has just arrived overhead (6..7 s).
struct Sink {
  double base_sum = 0, after_sum = 0;
  int base_n = 0, after_n = 0;
  double sink() const { return base_sum / base_n - after_sum / after_n; }
};

Sink fly_under(bool above) {
  dsl::Scenario s = fleet({{0, 0, 0}, {0.8, 0, 0}}, 9);
  command(s, 0.5, 0, dsl::Takeoff{0.6, 2, std::nullopt});
  command(s, 0.5, 1, dsl::Takeoff{1.0, 2, std::nullopt});
  // The other drone flies over drone 0 (or to a place beside it) and stays.
  command(s, 4.0, 1, above ? go_to(0, 0, 1.0, 2) : go_to(0.8, 0.8, 1.0, 2));
  Simulation sim(s, RunOptions{});
  EXPECT_TRUE(sim.diagnostics().empty());
  Sink out;
  while (sim.step()) {
    const double t = dsl::time_to_seconds(sim.now());
    const double z = sim.world().truth(0).position_m.z();
    if (t >= 3.0 && t < 4.0) out.base_sum += z, ++out.base_n;
    if (t >= 6.0 && t < 7.0) out.after_sum += z, ++out.after_n;
  }
  EXPECT_FALSE(sim.world().truth(0).crashed);
  EXPECT_FALSE(sim.world().truth(1).crashed);
  return out;
}

TEST(WorldFlight, ADroneFlyingUnderAnotherSinksMeasurably) {
  const double under = fly_under(true).sink();
  const double beside = fly_under(false).sink();
  std::printf("sink under %.4f beside %.4f\n", under, beside);
  EXPECT_GT(under, 0.025);   // its controller fights the wake, but it drops
  EXPECT_LT(beside, 0.015);  // out of the wake: it holds
  EXPECT_GT(under, 3 * beside);
}

// Where the contact model (runtime/world/contact.h) says a body is.
BodyMotion motion(const DroneTruth& t) {
  BodyMotion m;
  m.position_m = t.position_m;
  m.rotation = t.attitude.toRotationMatrix();
  return m;
}

// Two drones' contact shapes (hub and rotor spheres) overlap.
bool overlap(const DroneTruth& a, const DroneTruth& b) {
  ContactLoads c;
  const Airframe& af = airframe(DroneModel::Cf21);
  add_drone_contact(af, motion(a), af, motion(b), ContactParams{}, c);
  return c.touching;
}

bool touches_box(const DroneTruth& a, const Shape& box) {
  ContactLoads c;
  add_shape_contact(airframe(DroneModel::Cf21), motion(a), box, ContactParams{}, c);
  return c.touching;
}

TEST(WorldFlight, TwoDronesFlownIntoEachOtherAreReportedAtTheTickTheyTouch) {
  dsl::Scenario s = fleet({{0, 0, 0}, {1, 0, 0}}, 8);
  command(s, 0.5, 0, dsl::Takeoff{1.0, 2, std::nullopt});
  command(s, 0.5, 1, dsl::Takeoff{1.0, 2, std::nullopt});
  command(s, 4.0, 0, go_to(1, 0, 1, 2));  // into drone 1
  Simulation sim(s, RunOptions{});
  double touch_s = -1;
  while (sim.step())
    if (touch_s < 0 && overlap(sim.world().truth(0), sim.world().truth(1)))
      touch_s = dsl::time_to_seconds(sim.now());
  // The go_to ends at 6 s; the PID on the Kalman estimate trails its setpoint a little.
  ASSERT_GT(touch_s, 4.0);
  ASSERT_LT(touch_s, 6.5);
  const RunResult r = sim.result();
  int collisions = 0;
  for (const Event& e : r.events) {
    if (e.kind != "collision") continue;
    ++collisions;
    EXPECT_NEAR(e.time_s, touch_s, 1e-9) << e.drone;
  }
  EXPECT_EQ(collisions, 2);
  // Both crashed: motors off, and they came down.
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(sim.world().truth(i).crashed);
    EXPECT_LT(sim.world().truth(i).position_m.z(), 0.1);
  }
}

TEST(WorldFlight, ADroneFlownIntoAnObstacleIsReportedAtTheTickItHits) {
  dsl::Scenario s = fleet({{0, 0, 0}}, 8);
  s.world.obstacles.push_back(dsl::Obstacle::of(dsl::Box{{0.5, -0.5, 0}, {0.7, 0.5, 2}}));
  command(s, 0.5, 0, dsl::Takeoff{1.0, 2, std::nullopt});
  command(s, 4.0, 0, go_to(1.5, 0, 1, 2));
  Simulation sim(s, RunOptions{});
  double hit_s = -1;
  while (sim.step())
    if (hit_s < 0 && touches_box(sim.world().truth(0), Shape::box({0.5, -0.5, 0}, {0.7, 0.5, 2})))
      hit_s = dsl::time_to_seconds(sim.now());
  ASSERT_GT(hit_s, 4.0);
  const RunResult r = sim.result();
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events[0].kind, "obstacle");
  EXPECT_NEAR(r.events[0].time_s, hit_s, 1e-9);
  EXPECT_TRUE(sim.world().truth(0).crashed);
  EXPECT_LT(sim.world().truth(0).position_m.x(), 0.5);  // it never got through
}

TEST(WorldFlight, OneAndTwoThreadsGiveTheSameResult) {
  std::vector<dsl::Vec3> at;
  for (int i = 0; i < 8; ++i) at.push_back({0.5 * (i % 4), 0.5 * (i / 4), 0});
  dsl::Scenario s = fleet(at, 4);
  s.world.gust_mps = 0.5;  // seeded gusts, sensor noise on by default
  for (int i = 0; i < 8; ++i) {
    command(s, 0.2 + 0.05 * i, i, dsl::Takeoff{0.5 + 0.1 * i, 1.5, std::nullopt});
    command(s, 2.2, i, go_to(0.5 * (i % 4) + 0.2, 0.5 * (i / 4), 0.8, 1.5));
  }
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const RunResult a = run_scenario(s, one);
  const RunResult b = run_scenario(s, two);
  ASSERT_EQ(a.traces.size(), b.traces.size());
  for (std::size_t i = 0; i < a.traces.size(); ++i) {
    EXPECT_EQ(a.traces[i].x_m, b.traces[i].x_m) << i;
    EXPECT_EQ(a.traces[i].z_m, b.traces[i].z_m) << i;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].time_s, b.events[i].time_s);
    EXPECT_EQ(a.events[i].drone, b.events[i].drone);
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
  }
  EXPECT_EQ(a.separation_trace, b.separation_trace);
  // And the drones did fly.
  EXPECT_GT(a.traces[7].z_m.back(), 0.6);
}

}  // namespace
}  // namespace crazysim::rt
