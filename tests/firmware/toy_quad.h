// A minimal rigid quadrotor for closed-loop firmware tests (no Simbody: the real physics
// is runtime's), and cflib-packed high-level commands.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <vector>

#include "firmware/crazyflie.h"

namespace crazysim::fw::testing {

// "Perfect positioning": Kalman fed the pose given to set_true_pose at 100 Hz.
inline PlatformConfig perfect_positioning() {
  PlatformConfig c;
  c.estimator = BootEstimator::Kalman;
  c.perfect_pose_to_estimator = true;
  return c;
}

// A rigid quadrotor: motor i at (x, y), thrust by the prop cubic of V = pwm/65535 * vbat.
struct ToyQuad {
  double p[3] = {0, 0, 0}, v[3] = {0, 0, 0};
  double q[4] = {0, 0, 0, 1};  // x y z w
  double w[3] = {0, 0, 0};     // body rad/s
  double acc_body_g[3] = {0, 0, 1};
  PropTable t = prop_table(Propellers::Cf21Plus);
  double mass = 0.029, J[3] = {16.57e-6, 16.66e-6, 29.26e-6}, vbat = 4.0;
  // First-order motor lag (s), up and down (CrazySim's values): without it the
  // Mellinger controller's rate-derivative term has a loop gain above one per 2 ms step.
  double tau_up_s = 0.0125, tau_down_s = 0.025;
  double thrust_n[4] = {0, 0, 0, 0};

  void rot(double m[3][3]) const {
    const double x = q[0], y = q[1], z = q[2], s = q[3];
    m[0][0] = 1 - 2 * (y * y + z * z), m[0][1] = 2 * (x * y - s * z), m[0][2] = 2 * (x * z + s * y);
    m[1][0] = 2 * (x * y + s * z), m[1][1] = 1 - 2 * (x * x + z * z), m[1][2] = 2 * (y * z - s * x);
    m[2][0] = 2 * (x * z - s * y), m[2][1] = 2 * (y * z + s * x), m[2][2] = 1 - 2 * (x * x + y * y);
  }

  void step(const std::array<std::uint16_t, 4>& pwm, double dt) {
    const double a = 0.046 / std::sqrt(2.0);
    const double mx[4] = {a, -a, -a, a}, my[4] = {-a, -a, a, a};
    const double spin[4] = {-1, 1, -1, 1};  // reaction torque sign: M1, M3 CCW props
    double f[4], F = 0, tau[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      const double target =
          pwm[i] == 0 ? 0.0 : std::max(0.0, motor_thrust_n(t, pwm[i] / 65535.0 * vbat));
      const double lag_s = target > thrust_n[i] ? tau_up_s : tau_down_s;
      thrust_n[i] += (target - thrust_n[i]) * std::min(1.0, dt / lag_s);
      f[i] = thrust_n[i];
      F += f[i];
      tau[0] += my[i] * f[i];
      tau[1] += -mx[i] * f[i];
      tau[2] += spin[i] * t.thrust2torque_m * f[i];
    }
    double R[3][3];
    rot(R);
    double acc[3];
    for (int k = 0; k < 3; ++k) acc[k] = R[k][2] * F / mass - 0.01 * v[k];
    acc[2] -= 9.81;
    const bool on_ground = p[2] <= 0 && acc[2] <= 0;
    if (on_ground) {
      acc[0] = acc[1] = acc[2] = 0;
      v[0] = v[1] = v[2] = 0;
      w[0] = w[1] = w[2] = 0;
      p[2] = 0;
    } else {
      for (int k = 0; k < 3; ++k) w[k] += tau[k] / J[k] * dt;
      for (int k = 0; k < 3; ++k) {
        v[k] += acc[k] * dt;
        p[k] += v[k] * dt;
      }
      const double qx = q[0], qy = q[1], qz = q[2], qw = q[3];
      const double dq[4] = {
          0.5 * (qw * w[0] + qy * w[2] - qz * w[1]), 0.5 * (qw * w[1] + qz * w[0] - qx * w[2]),
          0.5 * (qw * w[2] + qx * w[1] - qy * w[0]), -0.5 * (qx * w[0] + qy * w[1] + qz * w[2])};
      double n = 0;
      for (int k = 0; k < 4; ++k) {
        q[k] += dq[k] * dt;
        n += q[k] * q[k];
      }
      for (int k = 0; k < 4; ++k) q[k] /= std::sqrt(n);
    }
    // Specific force in body frame, in g.
    double sw[3] = {acc[0], acc[1], acc[2] + 9.81};
    for (int k = 0; k < 3; ++k)
      acc_body_g[k] = (R[0][k] * sw[0] + R[1][k] * sw[1] + R[2][k] * sw[2]) / 9.81;
  }

  SensorInput sensors() const {
    SensorInput s;
    for (int k = 0; k < 3; ++k) {
      s.acc_g[k] = static_cast<float>(acc_body_g[k]);
      s.gyro_dps[k] = static_cast<float>(w[k] * 180.0 / M_PI);
    }
    s.vbat_v = static_cast<float>(vbat);
    s.baro_fresh = true;  // a perfect barometer reading the height
    s.baro_asl_m = static_cast<float>(p[2]);
    return s;
  }
  TruePose pose() const {
    TruePose tp;
    for (int k = 0; k < 3; ++k) {
      tp.pos_m[k] = static_cast<float>(p[k]);
      tp.vel_mps[k] = static_cast<float>(v[k]);
    }
    for (int k = 0; k < 4; ++k) tp.quat[k] = static_cast<float>(q[k]);
    return tp;
  }
};

inline CrtpPacket hl(std::initializer_list<float> floats, std::vector<std::uint8_t> head,
                     std::vector<std::uint8_t> tail_bytes_after_float_index = {},
                     int insert_at = -1) {
  std::vector<std::uint8_t> b = head;
  int i = 0;
  for (float f : floats) {
    if (i == insert_at)
      b.insert(b.end(), tail_bytes_after_float_index.begin(), tail_bytes_after_float_index.end());
    std::uint8_t t[4];
    std::memcpy(t, &f, 4);
    for (std::uint8_t byte : t) b.push_back(byte);  // (insert: GCC 12 -Wstringop-overflow)
    ++i;
  }
  return CrtpPacket::make(CrtpPort::HighLevelCommander, 0, b.data(), b.size());
}

// cflib takeoff/land: '<BBff?f' (cmd, group, height, yaw, useCurrentYaw, duration).
inline CrtpPacket takeoff_or_land(std::uint8_t cmd, float h, float d) {
  return hl({h, 0.0f, d}, {cmd, 0}, {1}, 2);
}
inline CrtpPacket go_to(float x, float y, float z, float d) {
  return hl({x, y, z, 0.0f, d}, {12, 0, 0, 0});
}

// EXT_POSE (port 6 ch 1 type 8) of the toy's true pose, as a motion-capture system sends.
inline CrtpPacket ext_pose(const ToyQuad& quad) {
  std::vector<std::uint8_t> b = {8};
  const float v[7] = {static_cast<float>(quad.p[0]), static_cast<float>(quad.p[1]),
                      static_cast<float>(quad.p[2]), static_cast<float>(quad.q[0]),
                      static_cast<float>(quad.q[1]), static_cast<float>(quad.q[2]),
                      static_cast<float>(quad.q[3])};
  for (float f : v) {
    std::uint8_t t[4];
    std::memcpy(t, &f, 4);
    for (std::uint8_t byte : t) b.push_back(byte);  // (insert: GCC 12 -Wstringop-overflow)
  }
  return CrtpPacket::make(CrtpPort::Localization, 1, b.data(), b.size());
}

// Runs `ms` ticks of firmware and toy physics.
inline void fly(Crazyflie& cf, ToyQuad& quad, int ms, int mocap_period_ms = 0) {
  for (int i = 0; i < ms; ++i) {
    if (mocap_period_ms > 0 && cf.tick_count() % static_cast<std::uint32_t>(mocap_period_ms) == 0) {
      cf.receive(ext_pose(quad));
    }
    cf.set_true_pose(quad.pose());
    cf.tick(quad.sensors());
    quad.step(cf.motor_pwm(), 0.001);
  }
}

}  // namespace crazysim::fw::testing
