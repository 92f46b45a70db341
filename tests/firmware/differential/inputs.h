// Inputs for the controller differential tests: a drone state, sensor sample and setpoint
// that wander (a random walk with a fixed seed, so a sequence exercises integrators and
// derivatives), and the setpoint kinds the commanders produce.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "firmware/math3d.h"
#include "firmware/stabilizer_types.h"

namespace crazysim::test {

enum class SetpointKind {
  Position,         // x, y, z, yaw absolute (high-level commander, position setpoints)
  PositionYawRate,  // x, y, z absolute, yaw rate
  Velocity,         // hover: x, y velocity (world), z absolute, yaw rate
  VelocityBody,     // hover with velocity in the yaw-aligned body frame
  VelocityZ,        // x, y, z velocity, yaw rate
  Attitude,         // roll, pitch absolute, thrust, yaw rate (manual flight)
  AttitudeYaw,      // roll, pitch, yaw absolute, thrust
  AttitudeAltHold,  // roll, pitch absolute, z velocity, yaw rate
  Rate,             // roll, pitch rate, thrust, yaw rate
  Quaternion,       // x, y, z absolute, attitude quaternion (full-state setpoints)
  Count
};

inline const char* kind_name(SetpointKind k) {
  static const char* const names[] = {
      "Position", "PositionYawRate", "Velocity",        "VelocityBody", "VelocityZ",
      "Attitude", "AttitudeYaw",     "AttitudeAltHold", "Rate",         "Quaternion"};
  return names[static_cast<int>(k)];
}

class Wander {
 public:
  explicit Wander(std::uint32_t seed) : rng_(seed) {}

  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  // One step of the state and sensors (small moves), `jump` for a fresh random draw.
  void step(bool jump) {
    const float s = jump ? 1.0f : 0.02f;
    auto walk = [&](float& v, float range) {
      v = jump ? uniform(-range, range)
               : std::fmax(-range, std::fmin(range, v + s * uniform(-range, range)));
    };
    walk(roll_, 0.5f);
    walk(pitch_, 0.5f);
    walk(yaw_, 3.1f);
    walk(pos_.x, 2);
    walk(pos_.y, 2);
    walk(pos_.z, 2);
    walk(vel_.x, 1.5f);
    walk(vel_.y, 1.5f);
    walk(vel_.z, 1.5f);
    walk(gyro_.x, 200);
    walk(gyro_.y, 200);
    walk(gyro_.z, 200);
    walk(acc_z_, 1.5f);
  }

  fw::state_t state() const {
    fw::state_t st;
    const fw::Quat q = fw::rpy2quat({roll_, pitch_, yaw_});
    st.attitudeQuaternion = {q.x, q.y, q.z, q.w};
    st.attitude.roll = fw::degrees(roll_);
    st.attitude.pitch = -fw::degrees(pitch_);  // legacy sign
    st.attitude.yaw = fw::degrees(yaw_);
    st.position.x = pos_.x, st.position.y = pos_.y, st.position.z = pos_.z;
    st.velocity.x = vel_.x, st.velocity.y = vel_.y, st.velocity.z = vel_.z;
    return st;
  }

  fw::sensorData_t sensors() const {
    fw::sensorData_t s;
    s.gyro = {gyro_.x, gyro_.y, gyro_.z};
    s.acc = {0.01f * gyro_.x / 200, -0.01f * gyro_.y / 200, acc_z_};
    return s;
  }

  // A setpoint of `kind` with random targets; `thrust` for the kinds that carry one.
  fw::setpoint_t setpoint(SetpointKind kind, float thrust) {
    fw::setpoint_t sp;
    sp.position.x = uniform(-2, 2), sp.position.y = uniform(-2, 2), sp.position.z = uniform(0, 2);
    sp.velocity.x = uniform(-1, 1), sp.velocity.y = uniform(-1, 1), sp.velocity.z = uniform(-1, 1);
    sp.acceleration.x = uniform(-2, 2), sp.acceleration.y = uniform(-2, 2);
    sp.acceleration.z = uniform(-2, 2);
    sp.attitude.roll = uniform(-25, 25), sp.attitude.pitch = uniform(-25, 25);
    sp.attitude.yaw = uniform(-180, 180);
    sp.attitudeRate.roll = uniform(-150, 150), sp.attitudeRate.pitch = uniform(-150, 150);
    sp.attitudeRate.yaw = uniform(-150, 150);
    const fw::Quat q = fw::rpy2quat({uniform(-0.4f, 0.4f), uniform(-0.4f, 0.4f), uniform(-3, 3)});
    sp.attitudeQuaternion = {q.x, q.y, q.z, q.w};
    sp.thrust = thrust;
    using fw::modeAbs, fw::modeVelocity, fw::modeDisable;
    auto& m = sp.mode;
    switch (kind) {
      case SetpointKind::Position:
        m.x = m.y = m.z = m.yaw = modeAbs;
        break;
      case SetpointKind::PositionYawRate:
        m.x = m.y = m.z = modeAbs;
        m.yaw = modeVelocity;
        break;
      case SetpointKind::Velocity:
      case SetpointKind::VelocityBody:
        m.x = m.y = modeVelocity;
        m.z = modeAbs;
        m.yaw = modeVelocity;
        sp.velocity_body = kind == SetpointKind::VelocityBody;
        break;
      case SetpointKind::VelocityZ:
        m.x = m.y = m.z = m.yaw = modeVelocity;
        break;
      case SetpointKind::Attitude:
        m.roll = m.pitch = modeAbs;
        m.yaw = modeVelocity;
        break;
      case SetpointKind::AttitudeYaw:
        m.roll = m.pitch = m.yaw = modeAbs;
        break;
      case SetpointKind::AttitudeAltHold:
        m.roll = m.pitch = modeAbs;
        m.z = m.yaw = modeVelocity;
        break;
      case SetpointKind::Rate:
        m.roll = m.pitch = m.yaw = modeVelocity;
        break;
      case SetpointKind::Quaternion:
        m.x = m.y = m.z = modeAbs;
        m.quat = modeAbs;
        break;
      case SetpointKind::Count:
        break;
    }
    return sp;
  }

 private:
  std::mt19937 rng_;
  float roll_ = 0, pitch_ = 0, yaw_ = 0, acc_z_ = 1;
  fw::Vec3 pos_{0, 0, 1}, vel_, gyro_;
};

// The largest difference seen, and where.
struct MaxDiff {
  double value = 0;
  std::string where;
  void add(double a, double b, const std::string& what) {
    const double d = std::fabs(a - b);
    if (d > value || (std::isnan(d) && !std::isnan(value))) {
      value = d;
      where = what;
    }
  }
};

}  // namespace crazysim::test
