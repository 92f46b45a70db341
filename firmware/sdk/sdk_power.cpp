// pm.h: the simulated battery as the firmware's pm measures it (raw, V).
#include <algorithm>

#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"
#include "pm.h"

using crazysim::fw::sdk::current;

namespace {

const crazysim::fw::PowerManagement* pm() {
  auto* c = current();
  return c && c->stack ? &c->stack->pm : nullptr;
}

}  // namespace

extern "C" {

float pmGetBatteryVoltage(void) { return pm() ? pm()->battery_voltage() : 0.0f; }
float pmGetBatteryVoltageMin(void) { return pm() ? pm()->vbatMin : 0.0f; }
float pmGetBatteryVoltageMax(void) { return pm() ? pm()->vbatMax : 0.0f; }
bool pmIsBatteryLow(void) { return pm() ? pm()->is_battery_low() : false; }
bool pmIsChargerConnected(void) { return false; }
bool pmIsCharging(void) { return false; }
bool pmIsDischarging(void) { return true; }

}  // extern "C"
