// What the runtime needs of one drone's flight software, whichever it is: crazysim's
// re-implementation of the Crazyflie stack (fw::Crazyflie, firmware/crazyflie.h) or a
// crazyflie-firmware checkout built and booted per drone (runtime/fwloop). Sensor samples
// in, motor PWM out, CRTP packets in and out, one 1 ms tick at a time; params and logs by
// their real names. Units follow the real firmware inside (deg, g, PWM counts); the inputs
// are documented per field.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "firmware/crtp.h"
#include "firmware/registry.h"  // VarType, Registry

namespace crazysim::fw {

// One 1 kHz sample of what the real sensors deliver.
struct SensorInput {
  float acc_g[3] = {0, 0, 1};     // body-frame specific force, g (about +1 z at rest)
  float gyro_dps[3] = {0, 0, 0};  // body-frame angular rate, deg/s
  bool baro_fresh = false;        // a new 50 Hz barometer sample
  float baro_asl_m = 0;           // barometric altitude, m
  bool tof_fresh = false;         // flow deck: new ToF range sample
  float tof_m = 0;                // range along the body -z axis, m; +inf: out of range
  bool flow_fresh = false;        // flow deck: new optical-flow sample
  // Accumulated counts since the last sample, in the deck's units (10 per pixel of motion).
  // The Kalman filter expects, with k = 35 px * flow_dt_s / 0.71674 rad and z the height:
  //   flow_dpixel_x / 10 = k (vx_body * R22 / z - omega_y),
  //   flow_dpixel_y / 10 = k (vy_body * R22 / z + omega_x)   (omega: body rates, rad/s).
  float flow_dpixel_x = 0;
  float flow_dpixel_y = 0;
  float flow_dt_s = 0;  // time the flow counts cover, s
  float vbat_v = 4.2f;  // battery terminal voltage, V
  // Multi-ranger: a new round of its five ranges (front, back, left, right, up: along the
  // body's +x, -x, +y, -y, +z), m; +inf: nothing valid in range.
  bool ranges_fresh = false;
  float ranges_m[5] = {0, 0, 0, 0, 0};
};

// "Perfect positioning": the true pose handed to the estimator (with
// PlatformConfig::perfect_pose_to_estimator), as the reference simulator does. World frame
// (x forward, y left, z up), SI.
struct TruePose {
  float pos_m[3] = {0, 0, 0};
  float vel_mps[3] = {0, 0, 0};
  float quat[4] = {0, 0, 0, 1};    // x, y, z, w
  float omega_rps[3] = {0, 0, 0};  // body frame
};

class Drone {
 public:
  virtual ~Drone() = default;

  // A packet from the radio (uplink); `broadcast`: it came as a radio broadcast.
  virtual void receive(const CrtpPacket& packet, bool broadcast = false) = 0;
  // The link's received signal strength as the nRF reports it (radio.rssi: -dBm, e.g. 40).
  virtual void set_link_rssi(std::uint8_t minus_dbm) = 0;
  // One 1 ms tick.
  virtual void tick(const SensorInput& sensors) = 0;
  // Perfect positioning: the true pose for the estimator, before the tick (a drone that is
  // not configured for it ignores it).
  virtual void set_true_pose(const TruePose& pose) = 0;
  // Motor PWM counts M1..M4 after the last tick (0..65535).
  virtual std::array<std::uint16_t, 4> motor_pwm() const = 0;

  // What an observer outside the drone sees after a tick (the runtime's monitors and
  // plots): whether any motor runs, and the position setpoint (m, world frame) while it
  // flies a plan (takeoff, go_to, land, spiral, an uploaded trajectory, and the hold after
  // them).
  struct Observables {
    bool motors_running = false;
    bool tumbled = false;  // the supervisor's tumble detection fired (motors stopped)
    bool plan_active = false;
    float plan_position_m[3] = {0, 0, 0};
    float estimate_m[3] = {0, 0, 0};  // the estimator's position (stateEstimate.x/y/z)
  };
  virtual Observables observables() const = 0;

  // A param or log variable found once by name, then read every tick without a lookup
  // (the runtime samples the ones its expectations read). Points at the drone's own
  // variable, so a param written at run time reads its new value. Null `ptr`: no such name.
  struct VariableHandle {
    const void* ptr = nullptr;
    VarType type = VarType::Float;
    bool compressed = false;  // stateEstimateZ / ctrltargetZ: computed only when read
  };
  virtual VariableHandle find_variable(const std::string& name, bool param) const = 0;
  // The variable's current value as a double; NaN for a null handle.
  virtual double read_variable(const VariableHandle& h) const = 0;

  // Packets produced since the last call (downlink), oldest first; the caller clears it.
  virtual std::vector<CrtpPacket>& outbox() = 0;

  // Introspection by real name, for the runtime and tests (not via CRTP).
  virtual bool set_param(const std::string& name, double value) = 0;
  // Sets a persistent param and stores it in the drone's storage, as a client's set then
  // persistent_store would; false for a name that is not a persistent param.
  virtual bool store_param(const std::string& name, double value) = 0;
  virtual std::optional<double> param(const std::string& name) const = 0;
  virtual std::optional<double> log_value(const std::string& name) const = 0;
  // The param and log tables in TOC order (what a client's TOC download sees).
  virtual const Registry& registry() const = 0;

  virtual std::uint32_t tick_count() const = 0;  // ms since boot

  // The flight software stopped itself (a fault of the real firmware under test: a failed
  // ASSERT, a hard fault...): its kind ("firmware_assert", ...) and a sentence naming the
  // drone and where; empty while it runs. A stopped drone's motors are off for good.
  virtual bool stopped() const { return false; }
  virtual std::string stop_kind() const { return {}; }
  virtual std::string stop_detail() const { return {}; }
};

}  // namespace crazysim::fw
