#include "runtime/sensors/flow_deck.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crazysim::rt {
namespace {

DroneTruth hovering(double z) {
  DroneTruth t;
  t.position_m = {0, 0, z};
  return t;
}

TEST(FlowDeck, RangeIsAlongTheBodyAxisToFloorOrBoxTop) {
  DroneTruth t = hovering(1.0);
  const Geometry floor_only;
  EXPECT_NEAR(FlowDeck::range_to_surface(t, floor_only), 1.0, 1e-12);
  t.attitude = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(FlowDeck::range_to_surface(t, floor_only), 1.0 / std::cos(0.3), 1e-12);
  t = hovering(1.0);
  Geometry with_box;
  with_box.shapes = {Shape::box({-0.5, -0.5, 0}, {0.5, 0.5, 0.4})};
  EXPECT_NEAR(FlowDeck::range_to_surface(t, with_box), 0.6, 1e-12);
  Geometry nothing;
  nothing.floor = false;
  EXPECT_LT(FlowDeck::range_to_surface(t, nothing), 0);  // nothing below
}

TEST(FlowDeck, TofAndFlowOnTheirTicksWithTheFirmwareModel) {
  FlowDeck deck(false, 1, 0);
  DroneTruth t = hovering(0.5);
  t.velocity_mps = {0.2, -0.1, 0};
  fw::SensorInput in;
  deck.sample(0, t, Geometry{}, in);
  EXPECT_TRUE(in.tof_fresh);
  EXPECT_TRUE(in.flow_fresh);
  EXPECT_NEAR(in.tof_m, 0.5, 1e-6);
  const double k = 10 * 0.01 * 35 / 0.71674;  // raw counts: 10 per motion pixel
  EXPECT_NEAR(in.flow_dpixel_x, k * 0.2 / 0.5, 1e-5);
  EXPECT_NEAR(in.flow_dpixel_y, k * -0.1 / 0.5, 1e-5);
  EXPECT_NEAR(in.flow_dt_s, 0.01, 1e-9);
  deck.sample(10, t, Geometry{}, in);
  EXPECT_FALSE(in.tof_fresh);
  EXPECT_TRUE(in.flow_fresh);
  deck.sample(25, t, Geometry{}, in);
  EXPECT_TRUE(in.tof_fresh);
  EXPECT_FALSE(in.flow_fresh);
  // A pure pitch rate moves the image the other way than forward flight.
  t.velocity_mps.setZero();
  t.omega_body_rps = {0, 0.5, 0};
  deck.sample(0, t, Geometry{}, in);
  EXPECT_NEAR(in.flow_dpixel_x, -k * 0.5, 1e-5);
}

// Out of range (4 m): still a sample on its tick, with nothing in it (+inf), so that a
// chip beneath a checkout can read its out-of-range value; the built-in stack skips it.
TEST(FlowDeck, AnOutOfRangeSampleCarriesInfinity) {
  FlowDeck deck(false, 1, 0);
  fw::SensorInput in;
  deck.sample(0, hovering(4.5), Geometry{}, in);
  EXPECT_TRUE(in.tof_fresh);
  EXPECT_TRUE(std::isinf(in.tof_m) && in.tof_m > 0);
  deck.sample(25, hovering(3.5), Geometry{}, in);
  EXPECT_TRUE(in.tof_fresh);
  EXPECT_NEAR(in.tof_m, 3.5, 1e-6);
}

}  // namespace
}  // namespace crazysim::rt
