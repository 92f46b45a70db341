#include "dsl/scenario.h"

namespace crazysim::dsl {

namespace {

template <typename E>
const char* find_name(const NameTable<E>& table, E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "?";
}

}  // namespace

const NameTable<DroneModel>& drone_model_names() {
  static const NameTable<DroneModel> table = {{DroneModel::Cf21, "cf21"},
                                              {DroneModel::Cf21Legacy, "cf21_legacy"},
                                              {DroneModel::Cf21Upgrade, "cf21_upgrade"}};
  return table;
}

const NameTable<ControllerKind>& controller_names() {
  static const NameTable<ControllerKind> table = {{ControllerKind::Pid, "pid"},
                                                  {ControllerKind::Mellinger, "mellinger"},
                                                  {ControllerKind::Indi, "indi"},
                                                  {ControllerKind::Brescianini, "brescianini"},
                                                  {ControllerKind::Lee, "lee"}};
  return table;
}

const NameTable<EstimatorKind>& estimator_names() {
  static const NameTable<EstimatorKind> table = {{EstimatorKind::Auto, "auto"},
                                                 {EstimatorKind::Complementary, "complementary"},
                                                 {EstimatorKind::Kalman, "kalman"},
                                                 {EstimatorKind::Ukf, "ukf"}};
  return table;
}

const char* name_of(DroneModel m) { return find_name(drone_model_names(), m); }
const char* name_of(ControllerKind c) { return find_name(controller_names(), c); }
const char* name_of(EstimatorKind e) { return find_name(estimator_names(), e); }

const NameTable<DeckKind>& deck_names() {
  static const NameTable<DeckKind> table = {{DeckKind::Multiranger, "multiranger"},
                                            {DeckKind::Zranger, "zranger"}};
  return table;
}

const char* name_of(DeckKind d) { return find_name(deck_names(), d); }

bool signal_is_bool(SignalKind k) {
  switch (k) {
    case SignalKind::Landed:
    case SignalKind::Crashed:
    case SignalKind::Flying:
    case SignalKind::Inside:
    case SignalKind::Outside:
      return true;
    default:
      return false;
  }
}

bool signal_is_of_set(SignalKind k) {
  return k == SignalKind::Separation || k == SignalKind::HorizontalSeparation ||
         k == SignalKind::VerticalSeparation;
}

}  // namespace crazysim::dsl
