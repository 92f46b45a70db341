#include "runtime/world/airframe.h"

#include <gtest/gtest.h>

namespace crazysim::rt {
namespace {

TEST(Airframe, OneRowPerModelOfTheScenario) {
  // Every model the language names has its row, found by the scenario's enum.
  for (const auto& [m, word] : dsl::drone_model_names()) {
    const Airframe& a = airframe(m);
    EXPECT_EQ(a.model, m) << word;
  }
  EXPECT_THROW(airframe(static_cast<DroneModel>(7)), std::invalid_argument);
}

TEST(Airframe, ThrustLimitsAreTheFirmwares) {
  // THRUST_MAX per motor as the firmware's platform tables give it (props.h), which the
  // ground station's MPC plans with: 0.12 N for the 2.1+ and legacy props, 0.18 N upgraded.
  EXPECT_DOUBLE_EQ(airframe(DroneModel::Cf21).thrust.thrust_max_N, 0.12);
  EXPECT_DOUBLE_EQ(airframe(DroneModel::Cf21Legacy).thrust.thrust_max_N, 0.12);
  EXPECT_DOUBLE_EQ(airframe(DroneModel::Cf21Upgrade).thrust.thrust_max_N, 0.18);
  for (DroneModel m : {DroneModel::Cf21, DroneModel::Cf21Legacy, DroneModel::Cf21Upgrade}) {
    const Airframe& a = airframe(m);
    const fw::PropTable t = fw::prop_table(a.props);
    EXPECT_EQ(a.thrust.thrust_max_N, t.thrust_max_n) << dsl::name_of(m);
    EXPECT_EQ(a.thrust.thrust_min_N, t.thrust_min_n) << dsl::name_of(m);
  }
  EXPECT_EQ(airframe(DroneModel::Cf21Legacy).props, fw::Propellers::Legacy);
  EXPECT_EQ(airframe(DroneModel::Cf21Upgrade).props, fw::Propellers::ThrustUpgrade);
}

}  // namespace
}  // namespace crazysim::rt
