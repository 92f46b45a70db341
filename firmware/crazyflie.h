// One Crazyflie's flight stack as an object: sensor samples in, motor PWM out,
// CRTP packets in and out. No file-level state: every drone owns one.
// Units follow the real firmware inside (deg, g, PWM counts); this facade's
// inputs are documented per field.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware/controller/controller.h"  // OutOfTreeController
#include "firmware/crtp.h"
#include "firmware/estimator/estimator_out_of_tree.h"  // OutOfTreeEstimator
#include "firmware/param_store.h"
#include "firmware/platform/props.h"  // Propellers and the prop tables
#include "firmware/registry.h"        // VarType

namespace crazysim::fw {

// One 1 kHz sample of what the real sensors deliver.
struct SensorInput {
  float acc_g[3] = {0, 0, 1};     // body-frame specific force, g (about +1 z at rest)
  float gyro_dps[3] = {0, 0, 0};  // body-frame angular rate, deg/s
  bool baro_fresh = false;        // a new 50 Hz barometer sample
  float baro_asl_m = 0;           // barometric altitude, m
  bool tof_fresh = false;         // flow deck: new ToF range sample
  float tof_m = 0;                // range along the body -z axis, m
  bool flow_fresh = false;        // flow deck: new optical-flow sample
  // Accumulated counts since the last sample, in the deck's units (10 per pixel of motion).
  // The Kalman filter expects, with k = 35 px * flow_dt_s / 0.71674 rad and z the height:
  //   flow_dpixel_x / 10 = k (vx_body * R22 / z - omega_y),
  //   flow_dpixel_y / 10 = k (vy_body * R22 / z + omega_x)   (omega: body rates, rad/s).
  float flow_dpixel_x = 0;
  float flow_dpixel_y = 0;
  float flow_dt_s = 0;  // time the flow counts cover, s
  float vbat_v = 4.2f;  // battery terminal voltage, V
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

// The estimator a drone boots with.
enum class BootEstimator {
  Auto,           // the real automatic choice: Kalman with a flow deck, else complementary
  Complementary,  // stabilizer.estimator = 1
  Kalman,         // stabilizer.estimator = 2 (what mocap labs configure)
  Ukf,            // stabilizer.estimator = 3 (the error-state UKF: flow deck, not mocap)
};

// Read-only description of the platform, fixed at boot.
struct PlatformConfig {
  Propellers props = Propellers::Cf21Plus;
  std::uint8_t radio_id = 0;  // last byte of the radio address (packed localization id)
  std::string name = "cf";    // device name
  bool flow_deck = false;     // selects Kalman at boot, as a real flow deck does
  // Writing `stabilizer.estimator` later switches estimators (as on a real drone).
  BootEstimator estimator = BootEstimator::Auto;
  // "Perfect" positioning for the real estimators: every 10 ms the pose given to
  // set_true_pose is queued as an external pose measurement (a noise-free motion capture
  // without radio or latency; std devs locSrv.extPosStdDev / extQuatStdDev). The
  // complementary estimator ignores it, as it ignores every position.
  bool perfect_pose_to_estimator = false;
  // The drone's persistent-param storage (its EEPROM). Shared so that a drone rebooted within
  // a run keeps what was stored, and so that a scenario can preload it; null: a fresh, empty
  // store of its own.
  std::shared_ptr<ParamStore> storage;
};

class Stack;     // the modules, in firmware/stack.h
class Registry;  // params and logs, in firmware/registry.h

class Crazyflie {
 public:
  explicit Crazyflie(const PlatformConfig& config);
  ~Crazyflie();
  Crazyflie(const Crazyflie&) = delete;
  Crazyflie& operator=(const Crazyflie&) = delete;

  // A packet from the radio (uplink). Malformed packets get the real answer or none.
  // `broadcast`: it came as a radio broadcast (counted in radio.numRxBc, else numRxUc).
  void receive(const CrtpPacket& packet, bool broadcast = false);
  // The link's received signal strength as the nRF reports it (radio.rssi: -dBm, e.g. 40).
  void set_link_rssi(std::uint8_t minus_dbm);

  // One 1 ms stabilizer tick.
  void tick(const SensorInput& sensors);

  // Perfect positioning: with PlatformConfig::perfect_pose_to_estimator the pose is queued
  // for the estimator every 10 ms; otherwise it is ignored and the estimators take positions
  // over CRTP (port 6) like a real drone.
  void set_true_pose(const TruePose& pose);

  // Motor PWM counts M1..M4 after the last tick (0..65535).
  std::array<std::uint16_t, 4> motor_pwm() const;

  // What an observer outside the drone sees after a tick (the runtime's monitors and
  // plots): whether any motor runs, and the high-level commander's position setpoint (m,
  // world frame) while it flies a plan (takeoff, go_to, land, spiral, an uploaded
  // trajectory, and the hold after them).
  struct Observables {
    bool motors_running = false;
    bool tumbled = false;  // the supervisor's tumble detection fired (motors stopped)
    bool plan_active = false;
    float plan_position_m[3] = {0, 0, 0};
    float estimate_m[3] = {0, 0, 0};  // the estimator's position (stateEstimate.x/y/z)
  };
  Observables observables() const;

  // A param or log variable found once by name, then read every tick without a lookup
  // (the runtime samples the ones its expectations read). Points at the module's own
  // variable, so a param written at run time reads its new value. Null `ptr`: no such name.
  struct VariableHandle {
    const void* ptr = nullptr;
    VarType type = VarType::Float;
    bool compressed = false;  // stateEstimateZ / ctrltargetZ: computed only when read
  };
  VariableHandle find_variable(const std::string& name, bool param) const;
  // The variable's current value as a double; NaN for a null handle. A compressed log is
  // brought up to date first (as a log block's read does); a rate log (stabilizer.rtStab,
  // ...) shows the rate of its latest window without starting a new one, so that reading
  // it changes nothing a client's log blocks see.
  double read_variable(const VariableHandle& h) const;

  // Packets produced since the last call (downlink), oldest first; the caller clears it.
  std::vector<CrtpPacket>& outbox();

  // Introspection by real name, for the runtime and tests (not via CRTP).
  bool set_param(const std::string& name, double value);
  // Sets a persistent param and stores it in the drone's storage, as a client's set then
  // persistent_store would; false for a name that is not a persistent param.
  bool store_param(const std::string& name, double value);
  std::optional<double> param(const std::string& name) const;
  std::optional<double> log_value(const std::string& name) const;
  // The param and log tables in TOC order (what a client's TOC download sees).
  const Registry& registry() const;

  std::uint32_t tick_count() const;  // ms since boot

  // Installs an out-of-tree controller; `stabilizer.controller = 6` runs it.
  void set_out_of_tree_controller(const OutOfTreeController& controller);
  // CONFIG_ESTIMATOR_OOT: an app's estimator replaces the built-in ones (an empty one
  // removes it).
  void set_out_of_tree_estimator(const OutOfTreeEstimator& estimator);

  // The modules themselves, for tests and tools inside the project (firmware/stack.h).
  Stack& stack();
  const Stack& stack() const;

 private:
  std::unique_ptr<Stack> stack_;
};

}  // namespace crazysim::fw
