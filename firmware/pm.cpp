#include "firmware/pm.h"

#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
// Open-circuit voltage of a LiPo cell at 0, 10, ... 90 % charge (the firmware's table).
constexpr float kLiPoChargeCurve[10] = {3.00f, 3.78f, 3.83f, 3.87f, 3.89f,
                                        3.92f, 3.96f, 4.00f, 4.04f, 4.10f};
}  // namespace

int pm_charge_tenths(float v) {
  if (v < kLiPoChargeCurve[0]) return 0;
  if (v > kLiPoChargeCurve[9]) return 9;
  int charge = 0;
  while (v > kLiPoChargeCurve[charge]) ++charge;
  return charge;
}

void PowerManagement::update(float vbat_raw_v, std::uint32_t now_ms, std::uint32_t tick) {
  if (!rate_do_execute(kPmSyslinkRateHz, tick)) return;
  syslink_update(vbat_raw_v);
  if (rate_do_execute(kPmTaskRateHz, tick)) task(now_ms);
}

void PowerManagement::syslink_update(float vbat_raw_v) {
  vbat = vbat_raw_v;
  vbatMV = static_cast<std::uint16_t>(vbat_raw_v * 1000.0f);
  if (vbat > vbatMax) vbatMax = vbat;
  if (vbat < vbatMin) vbatMin = vbat;
}

void PowerManagement::task(std::uint32_t now_ms) {
  if (!started_) {
    // The task takes its time stamps when it starts.
    started_ = true;
    low_since_ms_ = critical_since_ms_ = now_ms;
  }
  batteryLevel = static_cast<std::uint8_t>(pm_charge_tenths(vbat) * 10);
  // The time stamps follow the voltage while it is above each threshold.
  if (vbat > lowVoltage) low_since_ms_ = now_ms;
  if (vbat > criticalLowVoltage) critical_since_ms_ = now_ms;
  // No USB: battery, or lowPower once below pm.lowVoltage for longer than the timeout.
  state = now_ms - low_since_ms_ > kPmBatLowTimeoutMs ? pmLowPower : pmBattery;
  critical_expired_ =
      state == pmLowPower && now_ms - critical_since_ms_ > kPmBatCriticalLowTimeoutMs;
}

void PowerManagement::register_params(Registry& r) {
  r.add_log("pm", "vbat", VarType::Float, &vbat);
  r.add_log("pm", "vbatMV", VarType::Uint16, &vbatMV);
  r.add_log("pm", "extVbat", VarType::Float, &extVbat);
  r.add_log("pm", "extVbatMV", VarType::Uint16, &extVbatMV);
  r.add_log("pm", "extCurr", VarType::Float, &extCurr);
  r.add_log("pm", "chargeCurrent", VarType::Float, &chargeCurrent);
  r.add_log("pm", "state", VarType::Int8, &state);
  r.add_log("pm", "batteryLevel", VarType::Uint8, &batteryLevel);
  r.add_param("pm", "lowVoltage", VarType::Float, &lowVoltage, kParamCore | kParamPersistent);
  r.add_param("pm", "criticalLowVoltage", VarType::Float, &criticalLowVoltage,
              kParamCore | kParamPersistent);
}

}  // namespace crazysim::fw
