#include "runtime/sim/checkout_boot.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "runtime/fwbuild/firmware_build.h"
#include "runtime/fwloop/checkout_drone.h"
#include "runtime/sensors/sensor_suite.h"
#include "runtime/sim/fleet_setup.h"

namespace crazysim::rt {
namespace {

using Kind = dsl::PositioningSpec::Kind;

dsl::Diagnostic at_line(const dsl::DroneSpec& d, std::string message, std::string help) {
  dsl::Diagnostic diag;
  diag.file = d.firmware->file;
  diag.where = d.firmware->where;
  diag.message = std::move(message);
  diag.help = std::move(help);
  return diag;
}

// What the platform layer cannot simulate in a resolved configuration: a forced deck (its
// driver is not built), debug output on UART1 (no UART is simulated), a platform other than
// the Crazyflie 2.1 the simulated chip is. "" when it can fly.
std::string unsimulated_choice(const std::string& autoconf_path) {
  std::ifstream f(autoconf_path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("#define CONFIG_", 0) != 0) continue;
    const std::string def = line.substr(8);
    const std::string name = def.substr(0, def.find(' '));
    const std::string value = def.size() > name.size() ? def.substr(name.size() + 1) : "";
    if (name == "CONFIG_DECK_FORCE" && value != "\"none\"")
      return name + "=" + value + " (no deck driver is simulated)";
    if (name == "CONFIG_DEBUG_PRINT_ON_UART1")
      return name + " (no UART is simulated: the console goes over the radio)";
    if (name.rfind("CONFIG_PLATFORM_", 0) == 0 && name != "CONFIG_PLATFORM_CF2")
      return name + " (the simulated chip is a Crazyflie 2.1: CONFIG_PLATFORM_CF2)";
  }
  return "";
}

// Is CONFIG_`name` set in the resolved autoconf.h beside a linked module?
bool config_enabled(const std::string& module, const std::string& name) {
  std::ifstream f(std::filesystem::path(module).parent_path() / "include" / "generated" /
                  "autoconf.h");
  std::string line;
  const std::string want = "#define " + name + " ";
  while (std::getline(f, line))
    if (line.rfind(want, 0) == 0) return true;
  return false;
}

// The checkout's module, built once per process and configuration; "" (and diagnostics)
// when it does not build or cannot be simulated.
std::string module_for(const dsl::DroneSpec& d, std::map<std::string, std::string>& modules,
                       std::vector<dsl::Diagnostic>& diagnostics) {
  const std::string& dir = d.firmware->path;
  std::string key = dir + "\n" + d.firmware_config.config + "\n" + (d.app ? d.app->path : "");
  for (const auto& x : d.firmware_config.set) key += "\n" + x;
  auto it = modules.find(key);
  if (it != modules.end()) return it->second;
  std::string module;
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::path(dir) / "src" / "modules", ec)) {
    diagnostics.push_back(
        at_line(d, "`" + d.firmware->written + "` is not a crazyflie-firmware checkout",
                "the folder needs the firmware's src/ and Kconfig (resolved to " + dir + ")"));
  } else {
    fwbuild::FirmwareBuildOptions o;
    if (!d.firmware_config.config.empty()) o.config = d.firmware_config.config;
    o.set = d.firmware_config.set;
    if (d.app) o.app_dir = d.app->path;  // built into the checkout, as its own build does
    const fwbuild::FirmwareBuildResult r = fwbuild::build_firmware(dir, o);
    std::error_code e2;
    const std::string refused = !r.autoconf.empty() && std::filesystem::exists(r.autoconf, e2)
                                    ? unsimulated_choice(r.autoconf)
                                    : "";
    if (!refused.empty()) {
      diagnostics.push_back(at_line(
          d, "the checkout's configuration chooses what crazysim cannot simulate: " + refused,
          "change the block's `config`/`set` lines (docs/firmware-in-the-loop.md)"));
    } else if (r.ok && !r.module.empty()) {
      module = r.module;
    } else {
      std::string errors;
      for (std::size_t k = 0; k < r.errors.size() && k < 8; ++k) errors += "\n  " + r.errors[k];
      if (r.errors.size() > 8) errors += "\n  ... " + std::to_string(r.errors.size() - 8) + " more";
      diagnostics.push_back(at_line(
          d, "the checkout `" + d.firmware->written + "` does not build:" + errors,
          "`crazysim firmware build " + dir + " -v` shows every file and the compiler's output"));
    }
  }
  modules[key] = module;
  return module;
}

}  // namespace

std::unique_ptr<fw::Drone> boot_checkout_drone(const dsl::Scenario& s, int i,
                                               const FleetSetup& setup,
                                               std::map<std::string, std::string>& modules,
                                               std::vector<dsl::Diagnostic>& diagnostics) {
  const dsl::DroneSpec& d = s.drones[static_cast<std::size_t>(i)];
  const Kind kind = positioning_of(s, d).kind;
  // The platform layer has no model of these decks' chips yet (fw_decks.c: the flow deck
  // only): a drone flown without the deck it was given would fly something else.
  for (const dsl::DeckSpec& deck : d.decks) {
    dsl::Diagnostic diag =
        at_line(d,
                d.name + "'s " + dsl::name_of(deck.kind) +
                    " deck is not simulated beneath a checkout yet (the flow deck is)",
                "fly this drone on the built-in stack (drop `firmware`), or drop the deck");
    diag.where = deck.where;
    diagnostics.push_back(std::move(diag));
    return nullptr;
  }
  const std::string module = module_for(d, modules, diagnostics);
  if (module.empty()) return nullptr;
  // A flow deck the configuration cannot find or drive would leave the drone without its
  // only positioning, silently: refused at the line.
  if (kind == Kind::FlowDeck) {
    for (const char* needs :
         {"CONFIG_DECK_BACKEND_ONEWIRE", "CONFIG_DECK_FLOW", "CONFIG_DECK_ZRANGER2"}) {
      if (config_enabled(module, needs)) continue;
      diagnostics.push_back(at_line(
          d,
          d.name + " has a flow deck, which the checkout's configuration cannot " +
              (std::string(needs) == "CONFIG_DECK_BACKEND_ONEWIRE" ? "find" : "drive") + " (" +
              needs + " is not set)",
          std::string("add `set ") + needs + " = y` to the block (cf2_defconfig has it on)"));
      return nullptr;
    }
  }
  fwloop::CheckoutDrone::Config c;
  c.name = d.name;
  c.perfect_pose_to_estimator = kind == Kind::Perfect;
  c.flow_deck = kind == Kind::FlowDeck;
  // Its place on its radio is its id, as fw::PlatformConfig::radio_id (runtime/radio).
  c.radio_address = 0xE7E7E7E700ull | static_cast<std::uint8_t>(
                                          setup.places[static_cast<std::size_t>(i)].index_on_radio);
  std::string error;
  auto drone = fwloop::CheckoutDrone::load(module, c, &error);
  if (drone) {
    // At rest at its start pose, as a drone powered on and left still, on the sensors it
    // flies with: the same seed, so the same IMU biases, which the firmware calibrates
    // away at boot (another seed would give the flight other biases: a yaw drift of up
    // to 1 deg/s with nothing to correct it on a flow deck).
    const DroneBodyConfig& b = setup.bodies[static_cast<std::size_t>(i)];
    DroneTruth rest;
    rest.position_m = b.position_m;
    rest.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(b.yaw_rad, Eigen::Vector3d::UnitZ()));
    rest.on_ground = true;
    SensorSuite sensors(s.world, s.seed, i, sensor_decks(s, d));
    const auto at_rest = [&](std::uint64_t t, fw::SensorInput& sample) {
      sensors.sample(t, rest, sample);
    };
    if (!drone->boot(at_rest, &error)) drone.reset();
  }
  if (!drone) {
    diagnostics.push_back(at_line(d, d.name + "'s firmware does not boot: " + error,
                                  "its console (`crazysim run FILE`) says what it printed"));
    return nullptr;
  }
  // As a lab configures it: the estimator for its positioning, its controller. One the
  // configuration leaves out would not fly (the firmware keeps the one it has, so the
  // flight would quietly be another estimator's): refused at the line.
  if (kind != Kind::None || d.estimator != dsl::EstimatorKind::Auto) {
    int estimator = 2;
    if (d.estimator == dsl::EstimatorKind::Complementary) estimator = 1;
    if (d.estimator == dsl::EstimatorKind::Ukf) estimator = 3;
    const char* needs = estimator == 2   ? "CONFIG_ESTIMATOR_KALMAN_ENABLE"
                        : estimator == 3 ? "CONFIG_ESTIMATOR_UKF_ENABLE"
                                         : nullptr;
    if (needs != nullptr && !config_enabled(module, needs)) {
      diagnostics.push_back(
          at_line(d,
                  d.name + " flies the " + (estimator == 2 ? "Kalman filter" : "UKF") +
                      ", which the checkout's configuration leaves out (" + needs + " is not set)",
                  std::string("add `set ") + needs + " = y` to the block (cf2_defconfig has " +
                      (estimator == 3 ? "the UKF off" : "it on") + ")"));
      return nullptr;
    }
    drone->set_param("stabilizer.estimator", estimator);
  }
  if (d.controller != dsl::ControllerKind::Pid)
    drone->set_param("stabilizer.controller", static_cast<int>(d.controller) + 1);
  if (kind == Kind::FlowDeck) {
    // As on the built-in stack (fleet_setup.cpp): where it starts, for the Kalman filter.
    drone->set_param("kalman.initialX", d.position_m.x);
    drone->set_param("kalman.initialY", d.position_m.y);
    drone->set_param("kalman.initialZ", d.position_m.z);
    drone->set_param("kalman.initialYaw", d.yaw_rad);
    drone->set_param("kalman.resetEstimation", 1);
  }
  return drone;
}

}  // namespace crazysim::rt
