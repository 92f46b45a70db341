// Names of the real firmware for hardware a simulated Crazyflie does not have (lighthouse and
// UWB positioning, the health self tests, the buzzer, the Flapper, the MCU's ids...): served
// with the real type, flags and default so that clients that read or set them work, but
// inert: nothing reads a written value, and logs stay at their default. The table (with the
// reason for each) is firmware/absent_hardware.inc; firmware/README.md lists the groups.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/registry.h"

namespace crazysim::fw {

struct AbsentName {
  bool param;  // false: a log variable
  const char* name;
  VarType type;
  std::uint16_t flags;
  double default_value;
  const char* unit;
  const char* description;
  const char* reason;  // why a simulated drone cannot give it meaning
};

// Every absent name, in the table's order.
const std::vector<AbsentName>& absent_names();

class AbsentHardware {
 public:
  // Registers every absent name with storage of its own, set to its default.
  void register_params(Registry& r);

 private:
  std::vector<std::uint64_t> cells_;  // one 8-byte cell per name: stable addresses
};

}  // namespace crazysim::fw
