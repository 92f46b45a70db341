// A test rig: one drone's real flight stack closed around the Simbody world, fed by its IMU,
// barometer and battery, and optionally by motion capture (EXT_POSE, 100 Hz, noise and
// latency) straight to the firmware (no radio), plus cflib-shaped high-level commands.
#pragma once

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <vector>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "runtime/ground/mocap.h"
#include "runtime/sensors/imu.h"
#include "runtime/world/world.h"

namespace crazysim::rt::closed_loop {

inline fw::CrtpPacket hl_packet(std::vector<std::uint8_t> head, std::initializer_list<float> floats,
                                int bool_after_float = -1) {
  std::uint8_t b[fw::kCrtpMaxPayload] = {};
  std::size_t n = 0;
  for (std::uint8_t h : head) b[n++] = h;
  int i = 0;
  for (float f : floats) {
    if (i == bool_after_float) b[n++] = 1;  // useCurrentYaw
    std::memcpy(b + n, &f, 4);
    n += 4;
    ++i;
  }
  return fw::CrtpPacket::make(fw::CrtpPort::HighLevelCommander, 0, b, n);
}
// cflib: '<BBff?f' and '<BBBBfffff'.
inline fw::CrtpPacket takeoff(float h, float d) { return hl_packet({7, 0}, {h, 0.0f, d}, 2); }
inline fw::CrtpPacket land(float d) { return hl_packet({8, 0}, {0.0f, 0.0f, d}, 2); }
inline fw::CrtpPacket go_to(float x, float y, float z, float d) {
  return hl_packet({12, 0, 0, 0}, {x, y, z, 0.0f, d});
}

struct Rig {
  std::unique_ptr<World> world;
  std::unique_ptr<fw::Crazyflie> cf;
  std::unique_ptr<Imu> imu;
  std::unique_ptr<MotionCapture> mocap;
  std::vector<MocapPacket> due;
  dsl::SimTime now = 0;

  Rig(fw::BootEstimator estimator, int controller, bool with_mocap) {
    dsl::WorldSpec spec;  // sensor noise on: the real IMU model
    DroneBodyConfig body;
    world = std::make_unique<World>(spec, std::vector<DroneBodyConfig>{body}, 7);
    fw::PlatformConfig pc;
    pc.estimator = estimator;
    cf = std::make_unique<fw::Crazyflie>(pc);
    if (controller != 0) cf->set_param("stabilizer.controller", controller);
    imu = std::make_unique<Imu>(spec.sensor_noise, 7, 0);
    if (with_mocap) {
      MocapTarget t;
      t.drone = 0;
      mocap = std::make_unique<MotionCapture>(std::vector<MocapTarget>{t}, 7);
    }
  }

  void tick() {
    if (mocap) {
      due.clear();
      mocap->take_due(now, due);
      for (const auto& p : due) cf->receive(p.packet);
    }
    const DroneTruth& t = world->truth(0);
    fw::SensorInput s;
    imu->sample(t, s);
    s.baro_fresh = now % 20000 == 0;
    s.baro_asl_m = static_cast<float>(t.position_m.z());
    s.vbat_v = static_cast<float>(t.battery_v);
    cf->tick(s);
    cf->outbox().clear();
    world->begin_tick(now);
    world->set_motor_pwm(0, cf->motor_pwm());
    for (int p = 0; p < world->partition_count(); ++p) world->step_partition(p);
    world->end_tick();
    now += World::kStep;
    if (mocap) mocap->capture(now, *world);
  }
  void run_s(double s) {
    for (int i = 0; i < static_cast<int>(s * 1000); ++i) tick();
  }
  const DroneTruth& truth() const { return world->truth(0); }
};

struct Band {
  double lo = 1e9, hi = -1e9;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

}  // namespace crazysim::rt::closed_loop
