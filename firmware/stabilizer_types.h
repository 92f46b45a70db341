// The data that flows through one stabilizer tick, shaped like the real firmware's
// stabilizer_types.h (same field names and units) so that out-of-tree controllers port.
#pragma once

#include <cstdint>

namespace crazysim::fw {

struct Axis3f {
  float x = 0, y = 0, z = 0;
};

struct attitude_t {
  std::uint32_t timestamp = 0;  // ms
  float roll = 0;               // deg
  float pitch = 0;              // deg ("legacy" sign in state_t: positive = nose up)
  float yaw = 0;                // deg
};

// No timestamp, as in the real firmware (its union also names x..w q0..q3).
struct quaternion_t {
  float x = 0, y = 0, z = 0, w = 1;
};

struct vec3_s {
  std::uint32_t timestamp = 0;
  float x = 0, y = 0, z = 0;
};
using point_t = vec3_s;     // m
using velocity_t = vec3_s;  // m/s
using acc_t = vec3_s;       // m/s^2 in setpoints, g in state_t

struct baro_t {
  float pressure = 0;     // mbar
  float temperature = 0;  // degC
  float asl = 0;          // m
};

// One sample of the sensors as the estimators and controllers see them.
struct sensorData_t {
  Axis3f acc;   // g, body frame
  Axis3f gyro;  // deg/s, body frame
  Axis3f mag;   // gauss
  baro_t baro;
  std::uint64_t interruptTimestamp = 0;  // us
};

// The estimate: world frame (x forward, y left, z up).
struct state_t {
  attitude_t attitude;  // deg, legacy pitch sign
  quaternion_t attitudeQuaternion;
  point_t position;     // m
  velocity_t velocity;  // m/s
  acc_t acc;            // g, world frame, gravity removed
};

enum stab_mode_t : std::uint8_t { modeDisable = 0, modeAbs, modeVelocity };

struct setpoint_mode_t {
  stab_mode_t x = modeDisable, y = modeDisable, z = modeDisable;
  stab_mode_t roll = modeDisable, pitch = modeDisable, yaw = modeDisable;
  stab_mode_t quat = modeDisable;
};

struct setpoint_t {
  std::uint32_t timestamp = 0;  // ms, set by the commander when taken
  attitude_t attitude;          // deg
  attitude_t attitudeRate;      // deg/s
  quaternion_t attitudeQuaternion;
  float thrust = 0;  // PWM counts
  point_t position;  // m
  velocity_t velocity;
  acc_t acceleration;          // m/s^2
  vec3_s jerk;                 // m/s^3
  bool velocity_body = false;  // velocity in the yaw-aligned body frame
  setpoint_mode_t mode;
};

enum control_mode_t : std::uint8_t {
  controlModeLegacy = 0,   // roll/pitch/yaw int16 commands + thrust in PWM counts
  controlModeForceTorque,  // thrustSi N, torque N m
  controlModeForce,        // per-motor force N
};

// The controller's output. As in the real firmware the three modes share their storage
// (a union): read only the fields of `controlMode`.
struct control_t {
  union {
    struct {                          // controlModeLegacy
      std::int16_t roll, pitch, yaw;  // legacy commands
      float thrust;                   // PWM counts
    };
    struct {           // controlModeForceTorque
      float thrustSi;  // N
      union {          // N m
        float torque[3];
        struct {
          float torqueX, torqueY, torqueZ;
        };
      };
    };
    float normalizedForces[4] = {0, 0, 0, 0};  // controlModeForce, 0..1
  };
  control_mode_t controlMode = controlModeLegacy;
};

// Motor commands before the cap (may exceed 0..65535).
struct motors_thrust_uncapped_t {
  std::int32_t list[4] = {0, 0, 0, 0};
};

// Motor commands after the cap.
struct motors_thrust_pwm_t {
  std::uint16_t list[4] = {0, 0, 0, 0};
};

}  // namespace crazysim::fw
