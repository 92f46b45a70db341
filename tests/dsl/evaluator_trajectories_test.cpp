#include <cmath>
#include <fstream>

#include "tests/dsl/formula_access.h"
#include "tests/dsl/scenario_fixture.h"

namespace crazysim::dsl {
namespace {

using Trajectories = testing::ScenarioTest;

TEST_F(Trajectories, FollowWaysAndShapes) {
  Scenario s = ok(
      "let c = tilted_circle(radius: 0.5 m, rise: 0.3 m, omega: 0.75 rad/s, ramp: 0.1 /s) + (0, 0, "
      "1) m\n"
      "at 1 s: cf1.follow(c, by: mpc(horizon: 2 s, steps: 15, rate: 50 Hz, tau: 0.15 s, "
      "offset_free: false), until: 10 s)\n"
      "at 11 s: cf1.follow(lemniscate(radius: 1 m, phase: 90 deg, center: (0, 0, 1) m), by: "
      "stream(rate: 30 Hz))\n"
      "at 15 s: cf1.follow(helix(radius: 0.4 m, rise: 0.2 m))\n"
      "at 16 s: cf1.follow(line(from: (0, 0, 1) m, to: (1, 0, 1) m, duration: 2 s), by: onboard)\n"
      "at 18 s: cf1.follow(waypoints([(0, 0, 1) m, (1, 1, 1) m, (0, 1, 1) m], duration: 1 s))\n"
      "at 19 s: cf1.follow(c)\n");
  ASSERT_EQ(s.trajectories.size(), 5u);  // `c` is listed once
  const TrajectorySpec& c = s.trajectories[0];
  EXPECT_EQ(c.kind, TrajectorySpec::Kind::TiltedCircle);
  EXPECT_DOUBLE_EQ(c.radius_m, 0.5);
  EXPECT_DOUBLE_EQ(c.rise_m, 0.3);
  EXPECT_DOUBLE_EQ(c.omega_rps, 0.75);
  EXPECT_DOUBLE_EQ(c.ramp_per_s, 0.1);
  EXPECT_DOUBLE_EQ(c.offset_m.z, 1);
  const auto& f = std::get<Follow>(s.timeline[0].body);
  EXPECT_EQ(f.by, Follow::By::Mpc);
  EXPECT_EQ(f.trajectory, 0);
  EXPECT_DOUBLE_EQ(f.horizon_s, 2);
  EXPECT_EQ(f.steps, 15);
  EXPECT_DOUBLE_EQ(f.rate_hz, 50);
  EXPECT_DOUBLE_EQ(f.tau_s, 0.15);
  EXPECT_FALSE(f.offset_free);  // the default is true (docs/scenario-language.md)
  EXPECT_TRUE(Follow{}.offset_free);
  EXPECT_EQ(f.until, 10000000);
  const auto& st = std::get<Follow>(s.timeline[1].body);
  EXPECT_EQ(st.by, Follow::By::Stream);
  EXPECT_DOUBLE_EQ(st.rate_hz, 30);
  EXPECT_EQ(st.until, 0);
  EXPECT_NEAR(s.trajectories[1].phase_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(s.trajectories[2].kind, TrajectorySpec::Kind::Helix);
  EXPECT_EQ(std::get<Follow>(s.timeline[2].body).by, Follow::By::Onboard);
  EXPECT_EQ(s.trajectories[3].kind, TrajectorySpec::Kind::Line);
  EXPECT_EQ(s.trajectories[3].points_m.size(), 2u);
  EXPECT_DOUBLE_EQ(s.trajectories[3].duration_s, 2);
  EXPECT_EQ(s.trajectories[4].points_m.size(), 3u);
  EXPECT_EQ(std::get<Follow>(s.timeline[5].body).trajectory, 0);
}

TEST_F(Trajectories, PolynomialFileIsRelativeToTheScenario) {
  std::string dir = ::testing::TempDir();
  {
    std::ofstream out(dir + "fig8.csv");
    out << "Duration,x^0,x^1,x^2,x^3,x^4,x^5,x^6,x^7,y^0,y^1,y^2,y^3,y^4,y^5,y^6,y^7,z^0,z^1,z^2,"
           "z^3,z^4,z^5,z^6,z^7,yaw^0,yaw^1,yaw^2,yaw^3,yaw^4,yaw^5,yaw^6,yaw^7\n";
    out << "1.5";
    for (int i = 0; i < 32; ++i) out << ",0";
    out << "\n";
  }
  { std::ofstream(dir + "short.csv") << "1,2,3\n"; }
  std::string text =
      std::string(testing::kHeader) + "at 1 s: cf1.follow(polynomial(file: \"fig8.csv\"))\n";
  LoadResult r = load_scenario_text(text, dir + "p.scn");
  ASSERT_TRUE(r.ok()) << testing::diagnostics_text(r);
  EXPECT_EQ(r.variants[0].trajectories[0].kind, TrajectorySpec::Kind::Polynomial);
  EXPECT_EQ(r.variants[0].trajectories[0].file, "fig8.csv");  // the runtime resolves it
  text = std::string(testing::kHeader) + "at 1 s: cf1.follow(polynomial(file: \"short.csv\"))\n";
  r = load_scenario_text(text, dir + "p.scn");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "`short.csv`: line 1 has 3 numbers, a piece needs 33");
  EXPECT_EQ(errors("at 1 s: cf1.follow(polynomial(file: \"missing.csv\"))\n"),
            "4:37 cannot read the trajectory file `missing.csv`\n");
}

TEST_F(Trajectories, Errors) {
  EXPECT_EQ(errors("let c = circle(radius: 1 s)\n"),
            "4:24 `radius` needs length units, got seconds\n");
  EXPECT_EQ(errors("let c = circle(radius: 1 m, omega: 1 Hz)\n"),
            "4:36 `omega` needs angular rate units, got a rate (per second)\n");
  EXPECT_EQ(errors("at 1 s: cf1.follow(3 m)\n"),
            "4:20 `follow` needs a trajectory, got a quantity in metres\n");
  EXPECT_EQ(errors("at 1 s: cf1.follow(circle(radius: 1 m), by: mpc(steps: 500))\n"),
            "4:56 `steps` must be from 1 to 200\n");
}

// `TRAJECTORY from P` keeps the shape and records where it must start; `+` moves both.
TEST_F(Trajectories, FromAPositionSetsTheStart) {
  Scenario s =
      ok("drone cf2 at (2, 1, 0) m\n"
         "let c = circle(radius: 0.5 m) from cf2.position + (0, 0, 1) m\n"
         "at 1 s: cf1.follow(helix(radius: 0.4 m, rise: 0.2 m) from (1, 2, 3) m)\n"
         "at 2 s: cf2.follow(c)\n"
         "at 3 s: cf2.follow((c) + (0, 0, 0.5) m, by: stream(rate: 50 Hz))\n"
         "at 4 s: cf1.follow(circle(radius: 0.5 m, center: (0, 0, 1) m))\n");
  ASSERT_EQ(s.trajectories.size(), 4u);
  ASSERT_TRUE(s.trajectories[0].start_m.has_value());
  EXPECT_EQ(s.trajectories[0].kind, TrajectorySpec::Kind::Helix);
  EXPECT_DOUBLE_EQ(s.trajectories[0].start_m->z, 3);
  const TrajectorySpec& c = s.trajectories[1];
  EXPECT_DOUBLE_EQ(c.radius_m, 0.5);
  EXPECT_DOUBLE_EQ(c.start_m->x, 2);
  EXPECT_DOUBLE_EQ(c.start_m->y, 1);
  EXPECT_DOUBLE_EQ(c.start_m->z, 1);
  EXPECT_DOUBLE_EQ(s.trajectories[2].start_m->z, 1.5);
  EXPECT_FALSE(s.trajectories[3].start_m.has_value());  // `center:` is the centre
}

TEST_F(Trajectories, ALineFromAndMoved) {
  Scenario s = ok(
      "at 1 s: cf1.follow(line(from: (0, 0, 1) m, to: (1, 0, 1) m, duration: 2 s) from (2, 2, 1) "
      "m)\n"
      "at 4 s: cf1.follow(line(from: (0, 0, 1) m, to: (1, 0, 1) m, duration: 2 s) + (0, 0, 0.5) "
      "m)\n");
  ASSERT_EQ(s.trajectories.size(), 2u);
  EXPECT_EQ(s.trajectories[0].kind, TrajectorySpec::Kind::Line);
  EXPECT_DOUBLE_EQ(s.trajectories[0].start_m->x, 2);
  EXPECT_DOUBLE_EQ(s.trajectories[1].offset_m.z, 0.5);
}

TEST_F(Trajectories, FromErrors) {
  EXPECT_EQ(errors("let c = 3 m from (0, 0, 1) m\n"),
            "4:9 `from` places a trajectory at its start, got a quantity in metres before it\n");
  EXPECT_EQ(errors("let c = circle(radius: 1 m) from (0, 0) m\n"),
            "4:34 the start after `from` needs 3 components (x, y, z), got 2\n");
  // Outside brackets and `=`, `from` is still a window and a clause.
  Scenario s =
      ok("world { wind 0.5 m/s from 270 deg }\n"
         "radio { outage from 2 s to 3 s }\n"
         "expect altitude(cf1) <= 2 m from 1 s\n");
  EXPECT_EQ(testing::clause(s.expectations[0]).window.from, kUsPerSecond);
}

}  // namespace
}  // namespace crazysim::dsl
