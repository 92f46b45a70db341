#include "runtime/ground/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "tests/runtime/scenario_fixture.h"

namespace crazysim::rt {
namespace {

using Kind = dsl::TrajectorySpec::Kind;

dsl::TrajectorySpec spec_of(Kind kind) {
  dsl::TrajectorySpec s;
  s.kind = kind;
  return s;
}

// Velocity and acceleration are the derivatives of position (central differences).
void expect_consistent(const Trajectory& traj, double t0, double t1) {
  const double h = 1e-4;
  for (double t = t0; t <= t1; t += 0.37) {
    const TrajectoryPoint a = traj.at(t - h), b = traj.at(t), c = traj.at(t + h);
    const Eigen::Vector3d v_fd = (c.position_m - a.position_m) / (2 * h);
    const Eigen::Vector3d a_fd = (c.velocity_mps - a.velocity_mps) / (2 * h);
    EXPECT_LT((v_fd - b.velocity_mps).norm(), 1e-6) << "t = " << t;
    EXPECT_LT((a_fd - b.acceleration_mps2).norm(), 1e-5) << "t = " << t;
  }
}

TEST(Trajectory, LemniscateIsThePapersEquationWithoutRamp) {
  auto s = spec_of(Kind::Lemniscate);
  s.radius_m = 1;
  s.omega_rps = 0.75;
  s.offset_m = {0, 0, 1};
  const Trajectory traj(s);
  for (double t : {0.0, 0.5, 2.0, 7.3}) {
    const double w = 0.75;
    const TrajectoryPoint p = traj.at(t);
    EXPECT_NEAR(p.position_m.x(), std::sin(w * t), 1e-12);
    EXPECT_NEAR(p.position_m.y(), std::sin(w * t) * std::cos(w * t), 1e-12);
    EXPECT_NEAR(p.position_m.z(), 1.0, 1e-12);
    EXPECT_NEAR(p.velocity_mps.x(), w * std::cos(w * t), 1e-12);
    EXPECT_NEAR(p.velocity_mps.y(), w * std::cos(2 * w * t), 1e-12);
  }
  EXPECT_EQ(traj.duration_s(), 0);
  expect_consistent(traj, 0.1, 10);
}

TEST(Trajectory, TanhRampStartsAtRestAndReachesTheRate) {
  auto s = spec_of(Kind::Lemniscate);
  s.omega_rps = 0.75;
  s.ramp_per_s = 0.1;
  const Trajectory lem(s);
  EXPECT_NEAR(lem.at(0).velocity_mps.norm(), 0, 1e-12);
  EXPECT_NEAR(lem.at(0).position_m.norm(), 0, 1e-12);
  expect_consistent(lem, 0.1, 40);
  // On a circle of radius 1 the speed is the angular rate, 0.75 tanh(0.1 t).
  s.kind = Kind::Circle;
  s.radius_m = 1;
  const Trajectory circle(s);
  for (double t : {0.0, 1.0, 10.0, 60.0, 500.0})
    EXPECT_NEAR(circle.at(t).velocity_mps.norm(), 0.75 * std::tanh(0.1 * t), 1e-12) << t;
  // The angle is the integral of the rate: 0.75 ln(cosh(0.1 t)) / 0.1.
  const double angle = 0.75 * std::log(std::cosh(0.1 * 20)) / 0.1;
  EXPECT_NEAR(circle.at(20).position_m.y(), std::sin(angle), 1e-9);
}

TEST(Trajectory, TiltedCircleOfTheAuthors) {
  auto s = spec_of(Kind::TiltedCircle);
  s.radius_m = 0.5;
  s.rise_m = 0.3;
  s.omega_rps = 0.75;
  const Trajectory traj(s);
  for (double t : {0.0, 1.0, 3.3}) {
    const double a = 0.5, c = 0.3, th = 0.75 * t;
    const TrajectoryPoint p = traj.at(t);
    // The paper's x = a cos(w t) - a: a centre at (-a, 0, 0) (here the centre is 0).
    EXPECT_NEAR(p.position_m.x(), a * std::cos(th), 1e-12);
    EXPECT_NEAR(p.position_m.y(), a * std::sin(th), 1e-12);
    EXPECT_NEAR(p.position_m.z(), c * std::sin(th), 1e-12);
  }
  expect_consistent(traj, 0.1, 9);
}

TEST(Trajectory, PhaseMovesAlongTheSameCircle) {
  auto s = spec_of(Kind::Circle);
  s.radius_m = 1;
  s.offset_m = {1, 0, 1};
  const Trajectory a(s);
  s.phase_rad = M_PI / 2;
  const Trajectory b(s);
  // Same centre, start a quarter turn on.
  const Eigen::Vector3d centre(1, 0, 1);
  EXPECT_NEAR((a.at(0).position_m - Eigen::Vector3d(2, 0, 1)).norm(), 0, 1e-12);
  for (double t : {0.0, 1.0, 2.5}) {
    EXPECT_NEAR((a.at(t).position_m - centre).norm(), 1, 1e-12);
    EXPECT_NEAR((b.at(t).position_m - centre).norm(), 1, 1e-12);
  }
  EXPECT_NEAR((b.at(0).position_m - Eigen::Vector3d(1, 1, 1)).norm(), 0, 1e-12);
  expect_consistent(b, 0.1, 9);
}

TEST(Trajectory, HelixClimbsItsRisePerTurn) {
  auto s = spec_of(Kind::Helix);
  s.radius_m = 0.5;
  s.rise_m = 0.2;
  s.omega_rps = 1;
  const Trajectory traj(s);
  const TrajectoryPoint p = traj.at(2 * M_PI);
  EXPECT_NEAR(p.position_m.z(), 0.2, 1e-12);
  EXPECT_NEAR(p.position_m.x(), 0.5, 1e-12);
  expect_consistent(traj, 0.1, 9);
}

TEST(Trajectory, LineAndWaypointsStartAndStopAtRest) {
  auto s = spec_of(Kind::Line);
  s.points_m = {{1, 0, 0}};
  s.offset_m = {0, 0, 1};
  s.duration_s = 4;
  const Trajectory line(s);
  EXPECT_NEAR((line.at(0).position_m - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((line.at(4).position_m - Eigen::Vector3d(1, 0, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((line.at(2).position_m - Eigen::Vector3d(0.5, 0, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(line.at(0).velocity_mps.norm() + line.at(4).velocity_mps.norm(), 0, 1e-12);
  EXPECT_NEAR((line.at(10).position_m - Eigen::Vector3d(1, 0, 1)).norm(), 0, 1e-12);
  EXPECT_EQ(line.duration_s(), 4);
  expect_consistent(line, 0.1, 3.9);

  auto w = spec_of(Kind::Waypoints);
  w.points_m = {{0, 0, 1}, {1, 0, 1}, {1, 2, 1}};
  w.duration_s = 6;  // 1 m then 2 m: 2 s then 4 s
  const Trajectory wp(w);
  EXPECT_NEAR((wp.at(2).position_m - Eigen::Vector3d(1, 0, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(wp.at(2).velocity_mps.norm(), 0, 1e-12);
  EXPECT_NEAR((wp.at(6).position_m - Eigen::Vector3d(1, 2, 1)).norm(), 0, 1e-12);
}

// `from P`: every shape starts at P, and keeps its form (a moved copy of the shape).
TEST(Trajectory, FromStartsAtTheGivenPoint) {
  const Eigen::Vector3d start(1, 2, 1.5);
  for (Kind kind : {Kind::Circle, Kind::TiltedCircle, Kind::Lemniscate, Kind::Helix, Kind::Line,
                    Kind::Waypoints}) {
    dsl::TrajectorySpec s = spec_of(kind);
    s.radius_m = 0.5;
    s.rise_m = 0.3;
    s.phase_rad = 0.4;
    s.offset_m = {0, 0, 1};
    s.duration_s = 2;
    s.points_m = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}};
    const Trajectory plain(s);
    s.start_m = dsl::Vec3{start.x(), start.y(), start.z()};
    const Trajectory moved(s);
    EXPECT_LT((moved.at(0).position_m - start).norm(), 1e-12) << static_cast<int>(kind);
    const Eigen::Vector3d shift = start - plain.at(0).position_m;
    for (double t : {0.3, 1.1, 1.9}) {
      EXPECT_LT((moved.at(t).position_m - plain.at(t).position_m - shift).norm(), 1e-12);
      EXPECT_LT((moved.at(t).velocity_mps - plain.at(t).velocity_mps).norm(), 1e-12);
    }
  }
}

// The reference's example, flown: a circle `from` the drone's hover point starts where the
// drone is (no jump); with `center:` there the drone first jumps out to the circle.
TEST(Trajectory, FromTheDronesPositionFliesWithoutAJump) {
  auto scenario = [](const std::string& shape) {
    return "scenario \"from\"\nduration 9 s\ndrone cf1 at (1, 1, 0) m\n"
           "at 0.5 s: cf1.takeoff(height: 1 m, duration: 2 s)\n"
           "at 4 s: cf1.follow(" +
           shape +
           ", by: stream(rate: 50 Hz), until: 9 s)\n"
           "expect start: tracking_error(cf1) <= 0.12 m during 4 s .. 4.2 s\n";
  };
  RunResult from = testing::fly(
      scenario("circle(radius: 0.5 m, omega: 0.5 rad/s) from cf1.position + (0, 0, 1) m"));
  ASSERT_EQ(from.expectations.size(), 1u);
  EXPECT_EQ(from.expectations[0].verdict, Verdict::Pass) << *from.expectations[0].margin;
  RunResult center = testing::fly(
      scenario("circle(radius: 0.5 m, omega: 0.5 rad/s, center: cf1.position + (0, 0, 1) m)"));
  EXPECT_EQ(center.expectations[0].verdict, Verdict::Fail);
  EXPECT_LT(*center.expectations[0].margin, -0.3);  // about 0.5 m off at the start
}

TEST(Trajectory, BadInputIsAClearError) {
  auto s = spec_of(Kind::Line);
  EXPECT_THROW(Trajectory{s}, TrajectoryError);
  s.points_m = {{1, 0, 0}};
  EXPECT_THROW(Trajectory{s}, TrajectoryError);  // no duration
  auto p = spec_of(Kind::Polynomial);
  p.file = "does/not/exist.csv";
  try {
    Trajectory t(p);
    FAIL();
  } catch (const TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("does/not/exist.csv"), std::string::npos);
  }
}

std::string piece_row(double duration, double x1) {
  // x = x1 * s, y = 0.5, z = 1 + s^2, yaw = 0.
  std::string r = std::to_string(duration);
  for (int axis = 0; axis < 4; ++axis)
    for (int i = 0; i < 8; ++i) {
      double c = 0;
      if (axis == 0 && i == 1) c = x1;
      if (axis == 1 && i == 0) c = 0.5;
      if (axis == 2 && i == 0) c = 1;
      if (axis == 2 && i == 2) c = 1;
      r += "," + std::to_string(c);
    }
  return r;
}

TEST(Trajectory, CrazyswarmCsvPieces) {
  const std::string csv =
      "Duration,x^0,x^1,x^2,x^3,x^4,x^5,x^6,x^7,y^0,y^1,y^2,y^3,y^4,y^5,"
      "y^6,y^7,z^0,z^1,z^2,z^3,z^4,z^5,z^6,z^7,yaw^0,yaw^1,yaw^2,yaw^3,"
      "yaw^4,yaw^5,yaw^6,yaw^7\n" +
      piece_row(1.5, 1) + "\n" + piece_row(2, -1) + "\n";
  const auto pieces = parse_poly_csv(csv, "t.csv");
  ASSERT_EQ(pieces.size(), 2u);
  const TrajectoryPoint p = eval_piece(pieces[0], 1);
  EXPECT_NEAR(p.position_m.x(), 1, 1e-12);
  EXPECT_NEAR(p.position_m.z(), 2, 1e-12);
  EXPECT_NEAR(p.velocity_mps.z(), 2, 1e-12);
  EXPECT_NEAR(p.acceleration_mps2.z(), 2, 1e-12);

  const std::string path = ::testing::TempDir() + "crazysim_traj_test.csv";
  {
    std::ofstream out(path);
    out << csv;
  }
  auto s = spec_of(Kind::Polynomial);
  s.file = path;
  s.offset_m = {0, 0, 0.5};
  const Trajectory traj(s);
  EXPECT_NEAR(traj.duration_s(), 3.5, 1e-12);
  // 0.5 s into the second piece: x = -0.5, z = 1.5 + 0.25.
  EXPECT_NEAR(traj.at(2).position_m.x(), -0.5, 1e-12);
  EXPECT_NEAR(traj.at(2).position_m.z(), 1.75, 1e-12);
  std::remove(path.c_str());

  try {
    parse_poly_csv("1,2,3\n", "bad.csv");
    FAIL();
  } catch (const TrajectoryError& e) {
    EXPECT_EQ(std::string(e.what()),
              "bad.csv:1: expected 33 numbers (duration, then 8 coefficients for each of x, y, "
              "z, yaw), found 3");
  }
  EXPECT_THROW(parse_poly_csv(piece_row(1, 1) + "\n1,abc\n", "bad.csv"), TrajectoryError);
  EXPECT_EQ(parse_poly_csv("# file: figure8.csv\n" + csv + "\n# end\n", "c.csv").size(), 2u);
  EXPECT_THROW(parse_poly_csv(piece_row(0, 1) + "\n", "bad.csv"), TrajectoryError);
}

TEST(Trajectory, SampledPiecesFollowTheShape) {
  auto s = spec_of(Kind::Circle);
  s.radius_m = 0.5;
  s.omega_rps = 0.75;
  s.ramp_per_s = 0.5;
  s.offset_m = {0, 0, 1};
  const Trajectory traj(s);
  const auto pieces = sample_to_pieces(traj, 12, 1);
  ASSERT_EQ(pieces.size(), 12u);
  double worst = 0, t0 = 0;
  for (const auto& p : pieces) {
    for (double u = 0; u <= p.duration_s; u += 0.05)
      worst = std::max(worst, (eval_piece(p, u).position_m - traj.at(t0 + u).position_m).norm());
    t0 += p.duration_s;
  }
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace crazysim::rt
