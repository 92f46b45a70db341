// The drones of a scenario whose block says `firmware "DIR"`: the checkout built (once per
// checkout and process; runtime/fwbuild caches it across runs), one private copy booted per
// drone at rest at its start pose (runtime/fwloop), configured as a lab would (estimator,
// controller). What cannot be flown is a located error at the `firmware` line.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/scenario.h"
#include "firmware/drone.h"

namespace crazysim::rt {

struct FleetSetup;

// Builds (cached in `modules`, checkout path -> firmware.so or "" after a failure) and boots
// drone i's checkout. Null with a diagnostic when it cannot fly.
std::unique_ptr<fw::Drone> boot_checkout_drone(const dsl::Scenario& s, int i,
                                               const FleetSetup& setup,
                                               std::map<std::string, std::string>& modules,
                                               std::vector<dsl::Diagnostic>& diagnostics);

}  // namespace crazysim::rt
