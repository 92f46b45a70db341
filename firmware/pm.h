// Power management (pm): the battery voltage as the firmware sees it, low-passed.
#pragma once

#include <cstdint>

namespace crazysim::fw {

class Registry;

class PowerManagement {
 public:
  // One 1 kHz sample of the battery terminal voltage (V).
  void update(float vbat_raw_v) {
    // First-order low-pass, b = 0.01 per tick, starting at a full 4.2 V.
    vbat += 0.01f * (vbat_raw_v - vbat);
  }
  float battery_voltage() const { return vbat; }
  void register_params(Registry& r);

  float vbat = 4.2f;       // V, filtered
  std::uint8_t state = 0;  // 0 battery, 1 charging, 2 charged, 3 low power, 4 shutdown
};

}  // namespace crazysim::fw
