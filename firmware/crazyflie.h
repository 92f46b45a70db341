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
#include "firmware/drone.h"
#include "firmware/estimator/estimator_out_of_tree.h"  // OutOfTreeEstimator
#include "firmware/param_store.h"
#include "firmware/platform/props.h"  // Propellers and the prop tables
#include "firmware/registry.h"        // VarType

namespace crazysim::fw {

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
  bool multiranger = false;   // the Multi-ranger deck (range.front/back/left/right/up)
  bool zranger = false;       // the Z-ranger v2 deck (range.zrange, ToF to the estimator)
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

// The re-implementation of the flight stack (firmware/stack.h) as a drone.
class Crazyflie final : public Drone {
 public:
  explicit Crazyflie(const PlatformConfig& config);
  ~Crazyflie();
  Crazyflie(const Crazyflie&) = delete;
  Crazyflie& operator=(const Crazyflie&) = delete;

  // Malformed packets get the real answer or none; a broadcast is counted in
  // radio.numRxBc, else numRxUc.
  void receive(const CrtpPacket& packet, bool broadcast = false) override;
  void set_link_rssi(std::uint8_t minus_dbm) override;
  void tick(const SensorInput& sensors) override;
  // With PlatformConfig::perfect_pose_to_estimator the pose is queued for the estimator
  // every 10 ms; otherwise it is ignored and the estimators take positions over CRTP
  // (port 6) like a real drone.
  void set_true_pose(const TruePose& pose) override;

  std::array<std::uint16_t, 4> motor_pwm() const override;
  Observables observables() const override;
  VariableHandle find_variable(const std::string& name, bool param) const override;
  // A compressed log is brought up to date first (as a log block's read does); a rate log
  // (stabilizer.rtStab, ...) shows the rate of its latest window without starting a new
  // one, so that reading it changes nothing a client's log blocks see.
  double read_variable(const VariableHandle& h) const override;
  std::vector<CrtpPacket>& outbox() override;
  bool set_param(const std::string& name, double value) override;
  bool store_param(const std::string& name, double value) override;
  std::optional<double> param(const std::string& name) const override;
  std::optional<double> log_value(const std::string& name) const override;
  const Registry& registry() const override;
  std::uint32_t tick_count() const override;  // ms since boot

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
