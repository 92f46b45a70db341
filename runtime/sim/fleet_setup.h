// What the lock-step loop derives from a scenario once, before the first tick: the
// radio placement, the bodies, each drone's firmware booted as a lab would configure it
// and its params written, who gets motion capture (over the radio, and the ground
// station's own copy), and what the ground station knows of each airframe.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "dsl/diagnostic.h"
#include "dsl/scenario.h"
#include "firmware/crazyflie.h"
#include "runtime/ground/follow_player.h"
#include "runtime/ground/mocap.h"
#include "runtime/radio/radio.h"
#include "runtime/sensors/sensor_suite.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

// The drone's own positioning, else the scenario's.
const dsl::PositioningSpec& positioning_of(const dsl::Scenario& s, const dsl::DroneSpec& d);
// The sensing decks the drone carries (its positioning's flow deck and its `deck` lines).
SensorDecks sensor_decks(const dsl::Scenario& s, const dsl::DroneSpec& d);

// Computed once from the scenario, in this order; the simulation builds its parts from it.
struct FleetSetup {
  explicit FleetSetup(const dsl::Scenario& s);

  std::vector<dsl::RadioProfile> radios;  // the scenario's, or one default profile
  std::vector<int> radio_profile;         // per drone: its index in `radios`
  std::vector<RadioPlace> places;         // per drone: its radio and id on it
  std::vector<DroneBodyConfig> bodies;    // per drone: airframe, mass, start pose
  // The poses the ground station's own controllers (MPC) see: every drone with
  // positioning but a flow deck, at its mocap rate, noise and latency (perfect: exact).
  std::vector<MocapTarget> ground_mocap;
  std::vector<FollowDroneInfo> follow_info;  // per drone: nominal mass, THRUST_MAX
};

// One firmware per drone, booted with its platform (props, radio id, decks) and its
// estimator and controller: crazysim's re-implementation, or for a block that says
// `firmware "DIR"` that checkout (runtime/sim/checkout_boot.h). A checkout that cannot fly
// is a located error in `diagnostics` (the drone then holds an unflown re-implementation,
// so that the rest of the set-up can report its own errors too).
std::vector<std::unique_ptr<fw::Drone>> boot_firmware(const dsl::Scenario& s,
                                                      const FleetSetup& setup,
                                                      std::vector<dsl::Diagnostic>& diagnostics);

// The params each drone's block writes, once every drone has booted and loaded its app
// (an app's PARAM_ADD names are the drone's too). A param the firmware does not have (or
// cannot write) is a located error in `diagnostics`. A drone whose app failed to load
// (`skip`) is passed over: its error says why, a missing app param would only repeat it.
void write_block_params(const dsl::Scenario& s,
                        const std::vector<std::unique_ptr<fw::Drone>>& firmware,
                        const std::function<bool(int drone)>& skip,
                        std::vector<dsl::Diagnostic>& diagnostics);

// The drones positioned by motion capture over the radio: unicast, or packed broadcasts
// to the drones of one radio (runtime/ground/mocap.h).
std::vector<MocapTarget> radio_mocap_targets(const dsl::Scenario& s, const Radio& radio);

// Per radio: its drones positioned by motion capture (who hears its broadcasts).
std::vector<std::vector<int>> mocap_groups(const dsl::Scenario& s, const Radio& radio);

}  // namespace crazysim::rt
