// Power management (pm_stm32f4.c). The battery voltage as the nRF reports it over syslink
// every 10 ms (SYSLINK_SEND_PERIOD_MS), raw (pm.vbat, pm.vbatMV; the low-pass belongs to
// battery compensation, in the stabilizer), and the pm task every 100 ms (vTaskDelay(100)): the
// battery level from the LiPo charge table (0..90 %, steps of 10), the state (battery, charging,
// charged, lowPower, shutDown) with pm.lowVoltage held for 5 s entering lowPower. A simulated drone
// has no USB, so it is never charging or charged, and auto-shutdown is off as in the default build
// (CONFIG_PM_AUTO_SHUTDOWN=n): lowPower stays.
#pragma once

#include <cstdint>

namespace crazysim::fw {

class Registry;

enum PMStates : std::int8_t { pmBattery = 0, pmCharging, pmCharged, pmLowPower, pmShutDown };

constexpr int kPmSyslinkRateHz = 100;               // the nRF's battery-state packets
constexpr int kPmTaskRateHz = 10;                   // pmTask
constexpr std::uint32_t kPmBatLowTimeoutMs = 5000;  // DEFAULT_BAT_LOW_DURATION_TO_TRIGGER_SEC
constexpr std::uint32_t kPmBatCriticalLowTimeoutMs = 5000;  // the same, for critical
constexpr float kPmDefaultLowVoltage = 3.2f;                // DEFAULT_BAT_LOW_VOLTAGE (cf2)
constexpr float kPmDefaultCriticalLowVoltage = 3.0f;

// pmBatteryChargeFromVoltage: tenths of charge (0..9) of a LiPo at `v` volts.
int pm_charge_tenths(float v);

class PowerManagement {
 public:
  // Called every 1 kHz tick `tick` (stabilizer step) at `now_ms`; does work only on the
  // ticks of the nRF's report (100 Hz: takes `vbat_raw_v`) and of the pm task (10 Hz).
  void update(float vbat_raw_v, std::uint32_t now_ms, std::uint32_t tick);
  // pmSyslinkUpdate: one battery-state report from the nRF.
  void syslink_update(float vbat_raw_v);
  // One run of pmTask at `now_ms`.
  void task(std::uint32_t now_ms);
  float battery_voltage() const { return vbat; }
  bool is_battery_low() const { return state == pmLowPower; }
  // The critical-low timeout has passed in lowPower (what would shut a drone down).
  bool critical_low_expired() const { return critical_expired_; }
  void register_params(Registry& r);

  float vbat = 3.7f;            // V, raw (the real boots at 3.7 until the nRF reports)
  std::uint16_t vbatMV = 3700;  // mV
  float vbatMin = 6.0f, vbatMax = 0.0f;
  std::int8_t state = pmBattery;                            // PMStates
  std::uint8_t batteryLevel = 0;                            // %, 0..90 in steps of 10
  float lowVoltage = kPmDefaultLowVoltage;                  // pm.lowVoltage, V
  float criticalLowVoltage = kPmDefaultCriticalLowVoltage;  // pm.criticalLowVoltage, V
  // Inert: a Crazyflie without a battery-measurement deck or charger reads zero.
  float extVbat = 0, extCurr = 0, chargeCurrent = 0;
  std::uint16_t extVbatMV = 0;

 private:
  bool started_ = false;
  bool critical_expired_ = false;
  std::uint32_t low_since_ms_ = 0, critical_since_ms_ = 0;
};

}  // namespace crazysim::fw
