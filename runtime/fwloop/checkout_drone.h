// One drone flying a crazyflie-firmware checkout: its own private copy of the checkout's
// linked module (runtime/fwbuild, firmware.so), booted as the drone's main() does and
// stepped one 1 ms tick at a time on simulated time: the world's sensor sample in, the
// motors' PWM out, CRTP packets through the simulated nRF51 in both directions. Every call
// into the firmware runs under the fault guard (runtime/apps/app_guard.h): a failed ASSERT,
// a hard fault, a stack overflow, a heap exhausted or a reset stops this drone (motors off,
// as the real one stops) with an event naming the drone and, where there is one, the
// firmware's file:line; the caller flies the other drones on.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware/crazyflie.h"  // SensorInput
#include "firmware/crtp.h"
#include "runtime/fwbuild/firmware_module.h"

namespace crazysim::rt::fwloop {

class CheckoutDrone {
 public:
  // Simulated time a drone may take to boot, pass its self test and calibrate its gyro at
  // rest before its flight starts (a real drone is powered on and left still first).
  static constexpr int kMaxBootTicks = 10000;

  // Loads a private copy of `module` (a firmware.so) for the drone `name`. Null with
  // *error when it cannot be loaded or speaks another host interface.
  static std::unique_ptr<CheckoutDrone> load(const std::string& module, const std::string& name,
                                             std::string* error);
  ~CheckoutDrone();
  CheckoutDrone(const CheckoutDrone&) = delete;
  CheckoutDrone& operator=(const CheckoutDrone&) = delete;

  // Boots and runs ticks with `at_rest` as every sample until the firmware is up (self test
  // passed, system started, gyro calibrated). False with *error when it does not boot, stops
  // during boot, or is not up after kMaxBootTicks.
  bool boot(const fw::SensorInput& at_rest, std::string* error);
  // Ticks the boot took.
  int boot_ticks() const { return boot_ticks_; }

  // One tick with this sample; `poll`: a client is connected (the radio polls every ms).
  void tick(const fw::SensorInput& sensors, std::uint8_t rssi, bool poll);
  // A packet from the air, delivered by the next tick; false when the nRF51's queue is full.
  bool receive(const fw::CrtpPacket& packet, bool broadcast = false);
  // The packets the firmware sent to the air since the last call, oldest first.
  std::vector<fw::CrtpPacket> take_downlink();
  std::array<std::uint16_t, 4> motor_pwm() const;
  std::uint32_t ticks() const { return ticks_; }

  // The firmware stopped (a fault or a reset): it is not called again, its motors are off.
  bool stopped() const { return !stop_kind_.empty(); }
  // "firmware_assert", "firmware_hard_fault", "firmware_stack_overflow",
  // "firmware_malloc_failed", "firmware_reset", "firmware_runaway", ...
  const std::string& stop_kind() const { return stop_kind_; }
  // A sentence naming the drone, what happened and where.
  const std::string& stop_detail() const { return stop_detail_; }

  // The firmware's own TOC (its names, types, flags, in its order).
  const fwbuild::FirmwareToc& toc() const { return toc_; }
  // The current value of a param or log variable by name, read from the module's memory.
  std::optional<double> value(const std::string& name, bool param) const;
  // Writes a param's memory directly, as the drone's own defaults would be (a setup before
  // the flight, not a client's write: no callback runs). False for no such writable param.
  bool set_param(const std::string& name, double value);

 private:
  CheckoutDrone() = default;
  template <class Fn>
  bool call(const char* what, Fn&& fn);
  const fwbuild::TocEntry* find(const std::string& name, bool param) const;

  std::string name_;
  fwbuild::FirmwareModule module_;
  fwbuild::FirmwareToc toc_;
  struct Api;
  std::unique_ptr<Api> api_;
  std::uint32_t ticks_ = 0;
  int boot_ticks_ = 0;
  std::string stop_kind_, stop_detail_;
};

}  // namespace crazysim::rt::fwloop
