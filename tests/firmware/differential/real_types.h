// The real firmware's stabilizer structs as the host-built module (runtime/fwbuild, GCC on
// x86-64) lays them out, for calling its functions. state_t, sensorData_t and control_t
// are crazysim's own (the same bytes: tests/firmware/sdk/layout_test.cpp; control_t's
// controlMode is an int there and a byte here, at the same offset, and both structs are 20
// bytes). setpoint_t differs: its stab_mode_t is int-sized on the host (no -fshort-enums),
// one byte in crazysim as on the Crazyflie's own ARM build.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/stabilizer_types.h"

namespace crazysim::test {

struct RealSetpointMode {
  std::int32_t x, y, z, roll, pitch, yaw, quat;
};

struct RealSetpoint {
  std::uint32_t timestamp;
  fw::attitude_t attitude;
  fw::attitude_t attitudeRate;
  fw::quaternion_t attitudeQuaternion;
  float thrust;
  fw::point_t position;
  fw::velocity_t velocity;
  fw::acc_t acceleration;
  fw::vec3_s jerk;
  bool velocity_body;
  RealSetpointMode mode;
};
static_assert(offsetof(RealSetpoint, velocity_body) == offsetof(fw::setpoint_t, velocity_body));
static_assert(sizeof(RealSetpoint) == 152);

inline RealSetpoint to_real(const fw::setpoint_t& s) {
  RealSetpoint r{};
  r.timestamp = s.timestamp;
  r.attitude = s.attitude;
  r.attitudeRate = s.attitudeRate;
  r.attitudeQuaternion = s.attitudeQuaternion;
  r.thrust = s.thrust;
  r.position = s.position;
  r.velocity = s.velocity;
  r.acceleration = s.acceleration;
  r.jerk = s.jerk;
  r.velocity_body = s.velocity_body;
  r.mode = {s.mode.x, s.mode.y, s.mode.z, s.mode.roll, s.mode.pitch, s.mode.yaw, s.mode.quat};
  return r;
}

// The controllers' common signature: controllerX(control, setpoint, sensors, state, step).
using RealControllerFn = void (*)(fw::control_t*, const RealSetpoint*, const fw::sensorData_t*,
                                  const fw::state_t*, std::uint32_t);
using RealInitFn = void (*)();

}  // namespace crazysim::test
