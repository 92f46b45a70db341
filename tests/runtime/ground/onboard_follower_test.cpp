#include "runtime/ground/onboard_follower.h"

#include <gtest/gtest.h>

#include "runtime/client/packets.h"
#include "tests/runtime/ground/one_drone_bench.h"

namespace crazysim::rt {
namespace {

TEST(OnboardFollower, UploadsDefinesAndFliesTheCircleOnTheFirmware) {
  test_support::OneDroneBench b(Eigen::Vector3d(0.5, 0, 0));
  b.cf->receive(client::packets::hl_takeoff(1.0, 2.0));
  for (int i = 0; i < 4000; ++i) {
    b.tick();
    b.cf->outbox().clear();
  }
  dsl::TrajectorySpec s;
  s.kind = dsl::TrajectorySpec::Kind::Circle;
  s.radius_m = 0.5;
  s.omega_rps = 1.0;
  s.ramp_per_s = 1.0;
  s.offset_m = {0, 0, 1};
  auto traj = std::make_shared<Trajectory>(s);
  const auto pieces = pieces_for_onboard(*traj, 12);
  EXPECT_LE(pieces.size(), 31u);
  OnboardFollower f(traj, pieces, 1, 0, b.now);
  const dsl::SimTime asked = b.now;
  double worst = 0, worst_radial = 0;
  int packets = 0;
  for (int i = 0; i < 14000 && !f.done(); ++i) {
    for (const auto& p : f.tick(b.now)) {
      b.cf->receive(p);
      ++packets;
    }
    b.tick();
    for (const auto& p : b.cf->outbox()) f.receive(b.now, p);
    b.cf->outbox().clear();
    if (f.started() && b.now > f.start_time() + 2 * dsl::kUsPerSecond) {
      const Eigen::Vector3d p = b.truth().position_m;
      worst = std::max(worst, (p - f.reference(b.now).position_m).norm());
      const double radius = std::hypot(p.x(), p.y());
      worst_radial = std::max(worst_radial, std::abs(radius - 0.5));
    }
  }
  EXPECT_FALSE(f.failed());
  EXPECT_TRUE(f.done());
  // Count, details, 4 KB at most in 25-byte writes, define, start.
  EXPECT_EQ(packets, 2 + static_cast<int>((pieces.size() * 132 + 24) / 25) + 2);
  // Without a radio every request is answered within two ticks.
  EXPECT_LT(f.start_time() - asked, 2 * packets * 1000 + 1000);
  // The default PID has no velocity feed-forward (kff = 0): it trails the reference by about
  // 1 / kp_position = 0.5 s, 0.25 m at 0.5 m/s, but stays on the circle.
  EXPECT_LT(worst, 0.35);
  EXPECT_LT(worst_radial, 0.08);
  std::printf(
      "onboard circle: %d packets, started %.3f s after the command, worst error %.3f m, "
      "worst radial error %.3f m\n",
      packets, dsl::time_to_seconds(f.start_time() - asked), worst, worst_radial);
}

}  // namespace
}  // namespace crazysim::rt
