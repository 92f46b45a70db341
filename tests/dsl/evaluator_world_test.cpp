#include <cmath>

#include "tests/dsl/scenario_fixture.h"

namespace crazysim::dsl {
namespace {

using World = testing::ScenarioTest;

TEST_F(World, WorldSettings) {
  Scenario s =
      ok("world {\n  gravity 9.8 m/s^2\n  wind 2 m/s from 270 deg\n  gusts 0.3 m/s\n  ground on\n"
         "  obstacle box(min: (1, 1, 0) m, max: (2, 2, 1) m)\n  sensor_noise off\n}\n");
  EXPECT_DOUBLE_EQ(s.world.gravity_mps2, 9.8);
  EXPECT_NEAR(s.world.wind_mps.x, 2, 1e-12);  // from the west, blowing east
  EXPECT_NEAR(s.world.wind_mps.y, 0, 1e-12);
  EXPECT_DOUBLE_EQ(s.world.gust_mps, 0.3);
  EXPECT_TRUE(s.world.ground);
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.world.obstacles[0].box.max_m.z, 1);
  EXPECT_FALSE(s.world.sensor_noise);
}

TEST_F(World, CylindersAndARoom) {
  Scenario s =
      ok("world {\n  obstacle cylinder(base: (1, 0, 0) m, radius: 0.2 m, height: 1.5 m)\n"
         "  obstacle box(min: (2, -1, 0) m, max: (2.5, 1, 1) m)\n  room (6, 4, 3) m\n}\n");
  ASSERT_EQ(s.world.obstacles.size(), 2u);
  EXPECT_EQ(s.world.obstacles[0].shape, Obstacle::Shape::Cylinder);
  EXPECT_DOUBLE_EQ(s.world.obstacles[0].cylinder.radius_m, 0.2);
  EXPECT_DOUBLE_EQ(s.world.obstacles[0].cylinder.height_m, 1.5);
  EXPECT_EQ(s.world.obstacles[0].where.line, 5);
  EXPECT_EQ(s.world.obstacles[1].shape, Obstacle::Shape::Box);
  ASSERT_TRUE(s.world.room);
  EXPECT_DOUBLE_EQ(s.world.room->min_m.x, -3);
  EXPECT_DOUBLE_EQ(s.world.room->max_m.y, 2);
  EXPECT_DOUBLE_EQ(s.world.room->min_m.z, 0);
  EXPECT_DOUBLE_EQ(s.world.room->max_m.z, 3);
  Scenario b = ok("world { room box(min: (-1, -2, 0) m, max: (5, 2, 2.5) m) }\n");
  ASSERT_TRUE(b.world.room);
  EXPECT_DOUBLE_EQ(b.world.room->max_m.x, 5);
}

TEST_F(World, CylinderAndRoomErrors) {
  EXPECT_EQ(errors("world { obstacle cylinder(base: (1, 0, 0) m, radius: 0 m, height: 1 m) }\n"),
            "4:54 a cylinder needs a positive radius and height\n");
  EXPECT_EQ(errors("world { obstacle cylinder(base: (1, 0, 0) m, radius: 1 m) }\n"),
            "4:18 `cylinder` needs `height`\n");
  EXPECT_EQ(errors("world { obstacle sphere(r: 1 m) }\n"),
            "4:18 `obstacle` needs a `box(min: .., max: ..)` or a `cylinder(base: .., radius: .., "
            "height: ..)`, got `sphere(...)`\n");
  EXPECT_EQ(errors("world {\n  room (6, 4, 3) m\n  room (2, 2, 2) m\n}\n"),
            "6:3 the room is already declared on line 5\n");
  EXPECT_EQ(errors("world { room box(min: (0, 0, 0.5) m, max: (2, 2, 2) m) }\n"),
            "4:14 a room's floor is the ground: its `min` z must be 0 m\n");
  EXPECT_EQ(errors("world { room (6, -4, 3) m }\n"),
            "4:14 a room's size is positive on every axis\n");
}

TEST_F(World, DronesStartInFreeSpace) {
  EXPECT_EQ(errors("world { room (2, 2, 3) m }\ndrone far at (1.5, 0, 0) m\n"),
            "5:7 `far` starts outside the room declared on line 4\n");
  EXPECT_EQ(errors("world { obstacle cylinder(base: (1, 0, 0) m, radius: 0.3 m, height: 1 m) }\n"
                   "drone inner at (1.1, 0, 0) m\n"),
            "5:7 `inner` starts inside obstacle 1 (line 4)\n");
  // On an obstacle's top is not inside it.
  ok("world { obstacle box(min: (2, -1, 0) m, max: (3, 1, 0.5) m) }\n"
     "drone top at (2.5, 0, 0.5) m\n");
}

TEST_F(World, WindAsAVector) {
  Scenario s = ok("world { wind (0, 1, 0) m/s }\n");
  EXPECT_DOUBLE_EQ(s.world.wind_mps.y, 1);
}

TEST_F(World, RadioProfiles) {
  Scenario s = ok(
      "radio {\n  latency normal(mean: 8 ms, stddev: 3 ms)\n  loss 1 %\n  retries 3\n"
      "  bandwidth 1000 packets/s\n  outage from 2 s to 3 s\n}\n"
      "radio slow {\n  uplink_latency uniform(low: 10 ms, high: 30 ms)\n  downlink_latency 5 ms\n"
      "  drones_per_radio 4\n}\n"
      "radio odd { latency histogram([(5 ms, 3), (40 ms, 1)]) }\n"
      "drone cf2 at (1, 0, 0) m { radio slow }\n");
  ASSERT_EQ(s.radios.size(), 3u);
  const RadioProfile& d = s.radios[0];
  EXPECT_EQ(d.name, "");
  EXPECT_EQ(d.uplink.kind, LatencyModel::Kind::Normal);
  EXPECT_DOUBLE_EQ(d.uplink.a_s, 0.008);
  EXPECT_DOUBLE_EQ(d.downlink.b_s, 0.003);
  EXPECT_DOUBLE_EQ(d.loss, 0.01);
  EXPECT_EQ(d.retries, 3);
  EXPECT_DOUBLE_EQ(d.bandwidth_pps, 1000);
  ASSERT_EQ(d.outages.size(), 1u);
  EXPECT_EQ(d.outages[0].from, 2000000);
  EXPECT_EQ(d.outages[0].to, 3000000);
  const RadioProfile& slow = s.radios[1];
  EXPECT_EQ(slow.name, "slow");
  EXPECT_EQ(slow.uplink.kind, LatencyModel::Kind::Uniform);
  EXPECT_DOUBLE_EQ(slow.uplink.b_s, 0.03);
  EXPECT_EQ(slow.downlink.kind, LatencyModel::Kind::Constant);
  EXPECT_DOUBLE_EQ(slow.downlink.a_s, 0.005);
  EXPECT_EQ(slow.drones_per_radio, 4);
  EXPECT_EQ(s.radios[2].uplink.histogram.size(), 2u);
  // Bins as wide as the entries' spacing unless `bin:` says otherwise.
  EXPECT_NEAR(s.radios[2].uplink.histogram_bin_s, 35e-3, 1e-12);
  EXPECT_EQ(ok("radio { latency histogram([(5 ms, 3), (40 ms, 1)], bin: 0 ms) }\n")
                .radios[0]
                .uplink.histogram_bin_s,
            0.0);
  EXPECT_NEAR(ok("radio { latency histogram([(5 ms, 3), (6 ms, 1)], bin: 0.5 ms) }\n")
                  .radios[0]
                  .downlink.histogram_bin_s,
              0.5e-3, 1e-12);
  EXPECT_EQ(s.drones[1].radio, "slow");
  EXPECT_EQ(s.drones[0].radio, "");
}

TEST_F(World, RadioErrors) {
  EXPECT_EQ(errors("radio { loss 1 m }\n"), "4:14 `loss` is a plain number, got metres\n");
  EXPECT_EQ(errors("radio { latency uniform(low: 30 ms, high: 10 ms) }\n"),
            "4:17 `high` must not be below `low`\n");
  EXPECT_EQ(errors("radio { }\nradio { }\n"), "5:1 the default radio is already set on line 4\n");
  EXPECT_EQ(errors("radio a { }\nradio a { }\n"),
            "5:7 radio profile `a` is already declared on line 4\n");
  // One radio tells at most 256 drones apart (8-bit packed localization ids).
  EXPECT_EQ(errors("radio { drones_per_radio 300 }\n"),
            "4:26 `drones_per_radio` must be from 1 to 256, got 300\n");
  EXPECT_EQ(ok("radio { drones_per_radio 256 }\n").radios[0].drones_per_radio, 256);
}

TEST_F(World, Positioning) {
  Scenario s =
      ok("mocap { rate 120 Hz; noise 1 mm; latency 6 ms; send position }\n"
         "drone cf2 at (1, 0, 0) m { positioning perfect }\n"
         "drone cf3 at (2, 0, 0) m { positioning flowdeck }\n");
  EXPECT_EQ(s.positioning.kind, PositioningSpec::Kind::Mocap);
  EXPECT_DOUBLE_EQ(s.positioning.rate_hz, 120);
  EXPECT_DOUBLE_EQ(s.positioning.noise_m, 0.001);
  EXPECT_DOUBLE_EQ(s.positioning.latency_s, 0.006);
  EXPECT_FALSE(s.positioning.send_pose);
  EXPECT_FALSE(s.drones[0].positioning);
  ASSERT_TRUE(s.drones[1].positioning);
  EXPECT_EQ(s.drones[1].positioning->kind, PositioningSpec::Kind::Perfect);
  EXPECT_EQ(s.drones[2].positioning->kind, PositioningSpec::Kind::FlowDeck);
  EXPECT_EQ(ok("positioning perfect\n").positioning.kind, PositioningSpec::Kind::Perfect);
}

}  // namespace
}  // namespace crazysim::dsl
