#include "runtime/world/airframe.h"

#include <gtest/gtest.h>

namespace crazysim::rt {
namespace {

TEST(Airframe, OneRowPerModelFoundByItsName) {
  for (DroneModel m : {DroneModel::Cf21, DroneModel::Cf21Legacy, DroneModel::Cf21Upgrade}) {
    const Airframe& a = airframe(m);
    EXPECT_EQ(a.model, m);
    EXPECT_EQ(find_airframe(a.name), &a) << a.name;
  }
  EXPECT_EQ(find_airframe("cf3"), nullptr);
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
    EXPECT_EQ(a.thrust.thrust_max_N, t.thrust_max_n) << a.name;
    EXPECT_EQ(a.thrust.thrust_min_N, t.thrust_min_n) << a.name;
  }
  EXPECT_EQ(airframe(DroneModel::Cf21Legacy).props, fw::Propellers::Legacy);
  EXPECT_EQ(airframe(DroneModel::Cf21Upgrade).props, fw::Propellers::ThrustUpgrade);
}

}  // namespace
}  // namespace crazysim::rt
