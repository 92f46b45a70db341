#include "runtime/sim/fleet_setup.h"

#include <map>

#include "runtime/ground/timeline.h"
#include "runtime/sim/checkout_boot.h"

namespace crazysim::rt {
namespace {

using Kind = dsl::PositioningSpec::Kind;

std::vector<int> radio_profiles(const dsl::Scenario& s) {
  std::vector<int> out;
  for (const auto& d : s.drones) {
    int k = 0;
    for (std::size_t j = 0; j < s.radios.size(); ++j)
      if (s.radios[j].name == d.radio) k = static_cast<int>(j);
    out.push_back(k);
  }
  return out;
}

std::vector<MocapTarget> ground_mocap_targets(const dsl::Scenario& s) {
  std::vector<MocapTarget> out;
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    MocapTarget t;
    t.drone = static_cast<int>(i);  // unicast frames: the packed id is not used
    t.spec = positioning_of(s, s.drones[i]);
    if (t.spec.kind == Kind::FlowDeck || t.spec.kind == Kind::None) continue;
    if (t.spec.kind == Kind::Perfect) {
      t.spec.noise_m = 0;
      t.spec.latency_s = 0;
    }
    t.spec.send_pose = true;
    out.push_back(t);
  }
  return out;
}

// `estimator complementary | kalman | ukf` is honored; `auto` is Kalman for motion capture,
// perfect positioning and the flow deck, and for `positioning none` the real firmware's
// own choice at boot (fw::BootEstimator::Auto: complementary, as no deck asks for Kalman).
fw::BootEstimator boot_estimator(const dsl::DroneSpec& d, Kind kind) {
  if (d.estimator == dsl::EstimatorKind::Complementary) return fw::BootEstimator::Complementary;
  if (d.estimator == dsl::EstimatorKind::Ukf) return fw::BootEstimator::Ukf;
  if (d.estimator == dsl::EstimatorKind::Auto && kind == Kind::None) return fw::BootEstimator::Auto;
  return fw::BootEstimator::Kalman;
}

}  // namespace

const dsl::PositioningSpec& positioning_of(const dsl::Scenario& s, const dsl::DroneSpec& d) {
  return d.positioning ? *d.positioning : s.positioning;
}

SensorDecks sensor_decks(const dsl::Scenario& s, const dsl::DroneSpec& d) {
  SensorDecks decks;
  decks.flow = positioning_of(s, d).kind == dsl::PositioningSpec::Kind::FlowDeck;
  decks.zranger = d.has_deck(dsl::DeckKind::Zranger);
  decks.multiranger = d.has_deck(dsl::DeckKind::Multiranger);
  return decks;
}

FleetSetup::FleetSetup(const dsl::Scenario& s)
    : radios(s.radios.empty() ? std::vector<dsl::RadioProfile>{dsl::RadioProfile{}} : s.radios),
      radio_profile(radio_profiles(s)),
      places(place_on_radios(s.radios, radio_profile)),
      ground_mocap(ground_mocap_targets(s)) {
  for (const auto& d : s.drones) bodies.push_back(body_config(d));
  // What the ground station knows of each drone for its MPC: the nominal mass and the
  // firmware's THRUST_MAX for its propellers.
  for (const auto& b : bodies) {
    FollowDroneInfo f;
    f.mass_kg = b.mass_kg;
    f.thrust_max_per_motor_n = airframe(b.model).thrust.thrust_max_N;
    follow_info.push_back(f);
  }
}

// The estimator: a drone with positioning (motion capture, perfect, flow deck) flies
// Kalman, as labs configure it, unless its block says `estimator complementary`. The radio
// id (the last byte of its radio address, its id in packed localization packets) is its
// place on its radio: unique per radio (runtime/radio/radio.h, place_on_radios).
std::vector<std::unique_ptr<fw::Drone>> boot_firmware(const dsl::Scenario& s,
                                                      const FleetSetup& setup,
                                                      std::vector<dsl::Diagnostic>& diagnostics) {
  std::vector<std::unique_ptr<fw::Drone>> out;
  std::map<std::string, std::string> modules;  // checkout -> its firmware.so
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const auto& d = s.drones[i];
    if (!d.firmware && !d.firmware_config.empty()) {
      dsl::Diagnostic diag;
      diag.file = d.firmware_config.file;
      diag.where = d.firmware_config.config.empty() ? d.firmware_config.set_where.front()
                                                    : d.firmware_config.config_where;
      diag.message = d.name + "'s block chooses Kconfig options without a `firmware` line";
      diag.help = "`config` and `set CONFIG_X = ...` configure a checkout: add `firmware \"DIR\"`";
      diagnostics.push_back(std::move(diag));
    }
    if (d.firmware) {
      auto drone = boot_checkout_drone(s, static_cast<int>(i), setup, modules, diagnostics);
      if (drone) {
        out.push_back(std::move(drone));
        continue;
      }
    }
    const Kind kind = positioning_of(s, d).kind;
    fw::PlatformConfig pc;
    pc.name = d.name;
    pc.radio_id = static_cast<std::uint8_t>(setup.places[i].index_on_radio);
    pc.flow_deck = kind == Kind::FlowDeck;
    pc.multiranger = d.has_deck(dsl::DeckKind::Multiranger);
    pc.zranger = d.has_deck(dsl::DeckKind::Zranger);
    pc.props = airframe(setup.bodies[i].model).props;
    pc.estimator = boot_estimator(d, kind);
    // Perfect positioning: the true pose straight to the estimator (the tick hands it over).
    pc.perfect_pose_to_estimator = kind == Kind::Perfect;
    auto built_in = std::make_unique<fw::Crazyflie>(pc);
    fw::Crazyflie& cf = *built_in;
    out.push_back(std::move(built_in));
    // stabilizer.controller as a client would write it: 1 PID (the firmware's default),
    // 2 Mellinger, 3 INDI, 4 Brescianini, 5 Lee.
    if (d.controller != dsl::ControllerKind::Pid)
      cf.set_param("stabilizer.controller", static_cast<int>(d.controller) + 1);
    if (kind == Kind::FlowDeck) {
      // A flow deck measures motion, not position: labs tell the Kalman filter where the
      // drone starts (kalman.initialX/Y/Z/Yaw, as cflib's examples do).
      cf.set_param("kalman.initialX", d.position_m.x);
      cf.set_param("kalman.initialY", d.position_m.y);
      cf.set_param("kalman.initialZ", d.position_m.z);
      cf.set_param("kalman.initialYaw", d.yaw_rad);
      cf.set_param("kalman.resetEstimation", 1);
    }
  }
  return out;
}

void write_block_params(const dsl::Scenario& s,
                        const std::vector<std::unique_ptr<fw::Drone>>& firmware,
                        const std::function<bool(int drone)>& skip,
                        std::vector<dsl::Diagnostic>& diagnostics) {
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    if (skip && skip(static_cast<int>(i))) continue;
    for (const auto& p : s.drones[i].params) {
      fw::Drone& cf = *firmware[i];
      dsl::Diagnostic diag;
      diag.file = s.file;
      diag.where = p.where;
      if (std::string why = param_value_problem(cf, p.name, p.value); !why.empty()) {
        diag.message = why;
        diag.help = kParamValueHelp;
        diagnostics.push_back(std::move(diag));
        continue;
      }
      if (p.stored ? cf.store_param(p.name, p.value) : cf.set_param(p.name, p.value)) continue;
      if (p.stored && cf.param(p.name)) {
        diag.message = "`" + p.name + "` is not a persistent param: it cannot be stored";
        diag.help =
            "`stored` is for persistent params (`crazysim firmware params` marks them); "
            "use `param` to set it for this flight";
      } else {
        diag.message = "the firmware has no writable param `" + p.name + "`";
        diag.help =
            unwritable_param_help(cf, p.name, "`crazysim firmware params` lists every param");
      }
      diagnostics.push_back(std::move(diag));
    }
  }
}

std::vector<MocapTarget> radio_mocap_targets(const dsl::Scenario& s, const Radio& radio) {
  std::vector<MocapTarget> out;
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const dsl::PositioningSpec& p = positioning_of(s, s.drones[i]);
    if (p.kind != Kind::Mocap) continue;
    MocapTarget t;
    t.drone = static_cast<int>(i);
    t.radio_id = static_cast<std::uint8_t>(radio.index_on_radio(t.drone));  // as the firmware's
    t.group = radio.radio_of(t.drone);
    t.spec = p;
    out.push_back(t);
  }
  return out;
}

std::vector<std::vector<int>> mocap_groups(const dsl::Scenario& s, const Radio& radio) {
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    if (positioning_of(s, s.drones[i]).kind != Kind::Mocap) continue;
    const int r = radio.radio_of(static_cast<int>(i));
    if (static_cast<int>(out.size()) <= r) out.resize(r + 1);
    out[r].push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace crazysim::rt
