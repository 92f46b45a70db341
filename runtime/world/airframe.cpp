#include "runtime/world/airframe.h"

#include <iterator>
#include <stdexcept>

#include "firmware/platform/props.h"
#include "runtime/world/world.h"

namespace crazysim::rt {

namespace {

// The firmware's own table, so that its battery compensation cancels as on hardware.
ThrustCurve curve(fw::Propellers props) {
  const fw::PropTable t = fw::prop_table(props);
  return {t.c0, t.c1, t.c2, t.c3, t.thrust_min_n, t.thrust_max_n, t.thrust2torque_m};
}

Airframe make_cf21() {
  Airframe a;
  a.model = DroneModel::Cf21;
  a.mass_kg = 0.029;
  a.props = fw::Propellers::Cf21Plus;
  a.thrust = curve(a.props);
  return a;
}

Airframe make_legacy() {
  Airframe a = make_cf21();
  a.model = DroneModel::Cf21Legacy;
  a.props = fw::Propellers::Legacy;
  a.thrust = curve(a.props);
  a.rotor_radius_m = 0.023;
  return a;
}

Airframe make_upgrade() {
  Airframe a = make_cf21();
  a.model = DroneModel::Cf21Upgrade;
  a.mass_kg = 0.0325;
  // The kit adds mass at the motors: scale the inertia with the mass (an estimate).
  a.inertia_kgm2 *= 0.0325 / 0.029;
  a.props = fw::Propellers::ThrustUpgrade;
  a.thrust = curve(a.props);
  a.rotor_radius_m = 0.0275;
  return a;
}

// Indexed by DroneModel.
const Airframe kAirframes[] = {make_cf21(), make_legacy(), make_upgrade()};

}  // namespace

const Airframe& airframe(DroneModel model) {
  const auto i = static_cast<std::size_t>(model);
  if (i >= std::size(kAirframes) || kAirframes[i].model != model)
    throw std::invalid_argument(std::string("no airframe for drone model '") + dsl::name_of(model) +
                                "'");
  return kAirframes[i];
}

DroneBodyConfig body_config(const dsl::DroneSpec& spec) {
  const Airframe* preset = &airframe(spec.model);
  DroneBodyConfig c;
  c.model = preset->model;
  c.mass_kg = preset->mass_kg;
  c.inertia_kgm2 = preset->inertia_kgm2;
  if (spec.mass_kg) {
    if (!(*spec.mass_kg > 0)) throw std::invalid_argument("drone mass must be positive");
    // Decks and markers sit near the centre: scale the inertia with the mass.
    c.inertia_kgm2 *= *spec.mass_kg / c.mass_kg;
    c.mass_kg = *spec.mass_kg;
  }
  if (spec.battery_capacity_C) c.battery_capacity_Ah = *spec.battery_capacity_C / 3600;
  if (spec.battery_charge) c.battery_charge = *spec.battery_charge;
  c.position_m = {spec.position_m.x, spec.position_m.y, spec.position_m.z};
  c.yaw_rad = spec.yaw_rad;
  return c;
}

}  // namespace crazysim::rt
