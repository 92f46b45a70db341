#include "runtime/ground/mocap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "firmware/quatcompress.h"

namespace crazysim::rt {
namespace {

DroneBodyConfig at(double x, double y, double z) {
  DroneBodyConfig c;
  c.position_m = {x, y, z};
  return c;
}

float f32(const fw::CrtpPacket& p, int offset) {
  float v;
  std::memcpy(&v, p.data.data() + offset, 4);
  return v;
}
std::int16_t i16(const fw::CrtpPacket& p, int offset) {
  std::int16_t v;
  std::memcpy(&v, p.data.data() + offset, 2);
  return v;
}

TEST(Mocap, OneDroneGetsUnicastPosesAtTheRateAfterTheLatency) {
  World world(dsl::WorldSpec{}, {at(0.5, -0.25, 0)}, 1);
  MocapTarget t;
  t.spec.noise_m = 0;  // 100 Hz, 4 ms, poses
  MotionCapture mocap({t}, 1);
  std::vector<MocapPacket> out;
  for (dsl::SimTime now = 0; now <= 100000; now += 1000) {
    mocap.capture(now, world);
    mocap.take_due(now, out);
  }
  ASSERT_EQ(out.size(), 10u);  // frames at 0, 10, ..., 90 ms sent 4 ms later; 100 still due
  EXPECT_EQ(out[0].send_time, 4000);
  EXPECT_EQ(out[1].send_time, 14000);
  const fw::CrtpPacket& p = out[0].packet;
  EXPECT_EQ(out[0].drone, 0);
  EXPECT_EQ(p.port(), 6);
  EXPECT_EQ(p.channel(), 1);
  EXPECT_EQ(p.size, 29);
  EXPECT_EQ(p.data[0], 8);  // EXT_POSE
  EXPECT_FLOAT_EQ(f32(p, 1), 0.5f);
  EXPECT_FLOAT_EQ(f32(p, 5), -0.25f);
  EXPECT_FLOAT_EQ(f32(p, 25), 1.0f);  // qw
}

TEST(Mocap, ARateOfNoWholeTicksKeepsItsRate) {
  World world(dsl::WorldSpec{}, {at(0, 0, 0)}, 1);
  MocapTarget t;
  t.spec.noise_m = 0;
  t.spec.rate_hz = 30;  // a frame every 33.333 ms: at the tick at or after each
  t.spec.latency_s = 0;
  MotionCapture mocap({t}, 1);
  std::vector<MocapPacket> out;
  for (dsl::SimTime now = 0; now < 1000000; now += 1000) {
    mocap.capture(now, world);
    mocap.take_due(now, out);
  }
  ASSERT_EQ(out.size(), 30u);
  EXPECT_EQ(out[0].send_time, 0);
  EXPECT_EQ(out[1].send_time, 34000);
  EXPECT_EQ(out[2].send_time, 67000);
  EXPECT_EQ(out[3].send_time, 100000);
}

TEST(Mocap, AFleetGetsPackedBroadcastsWithCompressedQuaternions) {
  World world(dsl::WorldSpec{}, {at(0, 0, 0), at(1, 0, 0), at(2, 0, 0)}, 1);
  std::vector<MocapTarget> targets(3);
  for (int i = 0; i < 3; ++i) {
    targets[i].drone = i;
    targets[i].radio_id = static_cast<std::uint8_t>(10 + i);
    targets[i].spec.noise_m = 0;
    targets[i].spec.latency_s = 0;
  }
  MotionCapture mocap(targets, 1);
  std::vector<MocapPacket> out;
  mocap.capture(0, world);
  mocap.take_due(0, out);
  ASSERT_EQ(out.size(), 2u);  // 2 + 1 drones
  const fw::CrtpPacket& p = out[0].packet;
  EXPECT_EQ(out[0].drone, -1);
  EXPECT_EQ(out[0].group, 0);
  EXPECT_EQ(p.channel(), 1);
  EXPECT_EQ(p.data[0], 9);  // EXT_POSE_PACKED
  EXPECT_EQ(p.size, 23);
  EXPECT_EQ(p.data[1], 10);
  EXPECT_EQ(p.data[12], 11);
  EXPECT_EQ(i16(p, 13), 1000);  // x of drone 1 in mm
  std::uint32_t comp;
  std::memcpy(&comp, p.data.data() + 19, 4);
  float q[4];
  fw::quat_decompress(comp, q);
  EXPECT_NEAR(q[3], 1.0f, 1e-3);
  EXPECT_EQ(out[1].packet.size, 12);

  // Positions only: four a packet on channel 2.
  for (auto& t : targets) t.spec.send_pose = false;
  MotionCapture positions(targets, 1);
  out.clear();
  positions.capture(0, world);
  positions.take_due(0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].packet.channel(), 2);
  EXPECT_EQ(out[0].packet.size, 21);
  EXPECT_EQ(i16(out[0].packet, 15), 2000);
}

TEST(Mocap, NoiseHasItsSpreadAndFollowsTheSeed) {
  World world(dsl::WorldSpec{}, {at(0, 0, 1)}, 1);
  MocapTarget t;
  t.spec.noise_m = 0.002;
  t.spec.latency_s = 0;
  auto xs = [&](std::uint64_t seed) {
    MotionCapture m({t}, seed);
    std::vector<MocapPacket> out;
    for (dsl::SimTime now = 0; now < 2000 * 10000; now += 10000) {
      m.capture(now, world);
      m.take_due(now, out);
    }
    std::vector<float> v;
    for (auto& p : out) v.push_back(f32(p.packet, 1));
    return v;
  };
  const auto a = xs(3);
  double sum2 = 0;
  for (float x : a) sum2 += x * x;
  EXPECT_NEAR(std::sqrt(sum2 / a.size()), 0.002, 0.0002);
  EXPECT_EQ(a, xs(3));
  EXPECT_NE(a, xs(4));
}

}  // namespace
}  // namespace crazysim::rt
