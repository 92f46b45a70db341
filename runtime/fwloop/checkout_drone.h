// One drone flying a crazyflie-firmware checkout: its own private copy of the checkout's
// linked module (runtime/fwbuild, firmware.so), booted as the drone's main() does and
// stepped one 1 ms tick at a time on simulated time: the world's sensor sample in, the
// motors' PWM out, CRTP packets through the simulated nRF51 in both directions, params and
// logs by the firmware's own TOC (a Registry pointing into the module's memory). Every call
// into the firmware runs under the fault guard (runtime/apps/app_guard.h): a failed ASSERT,
// a hard fault, a stack overflow, a heap exhausted or a reset stops this drone (motors off,
// as the real one stops) with stop_kind()/stop_detail() naming the drone and, where there
// is one, the firmware's file:line; the caller flies the other drones on.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware/drone.h"
#include "firmware/registry.h"
#include "runtime/apps/by_function_log.h"
#include "runtime/fwbuild/firmware_module.h"

namespace crazysim::rt::fwloop {

class CheckoutDrone final : public fw::Drone {
 public:
  // Simulated time a drone may take to boot, pass its self test and calibrate its gyro at
  // rest before its flight starts (a real drone is powered on and left still first).
  static constexpr int kMaxBootTicks = 10000;

  struct Config {
    std::string name = "cf";  // in messages
    // Every 10 ms the pose given to set_true_pose goes to the estimator's queue (with
    // locSrv.extPosStdDev / extQuatStdDev), as fw::PlatformConfig's option of that name.
    bool perfect_pose_to_estimator = false;
    // The radio identity in its config block (crazysim_fw_config): the address's last byte
    // is the drone's id in packed localization broadcasts.
    std::uint8_t radio_channel = 80;
    std::uint64_t radio_address = 0xE7E7E7E7E7ull;
    // A Flow deck v2 on its connectors: the one-wire scan finds it, the firmware's own
    // flowdeck_v1v2.c and zranger2.c run on the tick's flow and ToF samples.
    bool flow_deck = false;
  };

  // Loads a private copy of `module` (a firmware.so). Null with *error when it cannot be
  // loaded or speaks another host interface.
  static std::unique_ptr<CheckoutDrone> load(const std::string& module, const Config& config,
                                             std::string* error);
  ~CheckoutDrone() override;
  CheckoutDrone(const CheckoutDrone&) = delete;
  CheckoutDrone& operator=(const CheckoutDrone&) = delete;

  // Boots and runs ticks with `at_rest` as every sample until the firmware is up (self test
  // passed, system started, gyro calibrated); the registry is the firmware's TOC from then
  // on. False with *error when it does not boot, stops during boot, is not up after
  // kMaxBootTicks, or its TOC has a type crazysim cannot read.
  // `at_rest(tick, sample)` fills the sensors' sample at each boot tick.
  using RestSampler = std::function<void(std::uint64_t tick, fw::SensorInput& sample)>;
  bool boot(const RestSampler& at_rest, std::string* error);
  // Ticks the boot took (the drone's clock at the flight's start).
  int boot_ticks() const { return boot_ticks_; }

  // fw::Drone. A packet from the air that finds the nRF51's queue full is lost, as over the
  // air; the radio polls every tick (a connected client), so every tick may bring a
  // downlink packet.
  void receive(const fw::CrtpPacket& packet, bool broadcast = false) override;
  void set_link_rssi(std::uint8_t minus_dbm) override { rssi_ = minus_dbm; }
  void tick(const fw::SensorInput& sensors) override;
  void set_true_pose(const fw::TruePose& pose) override;
  std::array<std::uint16_t, 4> motor_pwm() const override;
  // Motors: any nonzero; tumbled: supervisor.info bit 5; a plan: bit 8 (the high-level
  // commander flies) or bit 9 without bit 10 (its plan ended, it holds), with the
  // controller's setpoint ctrltarget.x/y/z; the estimate: stateEstimate.x/y/z.
  Observables observables() const override;
  VariableHandle find_variable(const std::string& name, bool param) const override;
  double read_variable(const VariableHandle& h) const override;
  std::vector<fw::CrtpPacket>& outbox() override { return outbox_; }
  // Writes the param's memory (a setup before the flight, as the drone's own defaults
  // would be); a param with a change callback is also written over CRTP, as a client
  // writes it, so that the firmware's param task runs the callback in the next tick.
  bool set_param(const std::string& name, double value) override;
  // Not yet: storing needs the firmware's own persistent-param command over CRTP (false).
  bool store_param(const std::string& name, double value) override;
  std::optional<double> param(const std::string& name) const override;
  std::optional<double> log_value(const std::string& name) const override;
  const fw::Registry& registry() const override { return registry_; }
  std::uint32_t tick_count() const override { return ticks_; }
  std::string stop_kind() const override { return stop_kind_; }
  std::string stop_detail() const override { return stop_detail_; }

  bool stopped() const override { return !stop_kind_.empty(); }
  // The firmware's own TOC (its names, types, flags, in its order).
  const fwbuild::FirmwareToc& toc() const { return toc_; }
  // A param or log's current value by name (nullopt: no such name).
  std::optional<double> value(const std::string& name, bool param) const;

 private:
  CheckoutDrone() = default;
  template <class Fn>
  bool call(const char* what, Fn&& fn);
  bool build_registry(std::string* error);
  void refresh_by_function_logs();
  void acquire_by_function_logs();
  void take_downlink();
  void drain_downlink();

  Config config_;
  fwbuild::FirmwareModule module_;
  fwbuild::FirmwareToc toc_;
  fw::Registry registry_;
  struct Api;
  std::unique_ptr<Api> api_;
  // LOG_ADD_BY_FUNCTION variables (their values refreshed after every tick), and a zero
  // for each param read through a getter (no address).
  std::deque<apps::ByFunctionLog> by_function_;
  std::vector<fw::CrtpPacket> outbox_;
  std::uint8_t rssi_ = 40;
  bool has_pose_ = false;
  fw::TruePose pose_;
  int ext_pos_std_ = -1, ext_quat_std_ = -1;  // registry indexes of locSrv's std devs
  int info_log_ = -1, target_log_[3] = {-1, -1, -1}, estimate_log_[3] = {-1, -1, -1};
  std::uint32_t ticks_ = 0;
  int boot_ticks_ = 0;
  std::string stop_kind_, stop_detail_;
};

}  // namespace crazysim::rt::fwloop
