#include "dsl/units.h"

#include <gtest/gtest.h>

namespace crazysim::dsl {
namespace {

TEST(Units, FactorsToSi) {
  EXPECT_DOUBLE_EQ(find_unit("ms")->to_si, 1e-3);
  EXPECT_DOUBLE_EQ(find_unit("cm")->to_si, 1e-2);
  EXPECT_DOUBLE_EQ(find_unit("mm")->to_si, 1e-3);
  EXPECT_NEAR(find_unit("deg")->to_si, 3.14159265358979 / 180, 1e-15);
  EXPECT_DOUBLE_EQ(find_unit("%")->to_si, 0.01);
  EXPECT_DOUBLE_EQ(find_unit("g")->to_si, 1e-3);
  EXPECT_FALSE(find_unit("meters"));
}

TEST(Units, DimensionsCombine) {
  EXPECT_EQ(Dim::length() / Dim::time(), Dim::speed());
  EXPECT_EQ(Dim::speed() / Dim::time(), Dim::acceleration());
  EXPECT_NE(Dim::length(), Dim::time());
  EXPECT_TRUE((Dim::length() / Dim::length()).dimensionless());
  EXPECT_EQ(find_unit("Hz")->dim, Dim::rate());
}

TEST(Units, Descriptions) {
  EXPECT_EQ(describe_dim(Dim::length()), "metres");
  EXPECT_EQ(describe_dim(Dim::time()), "seconds");
  EXPECT_EQ(describe_dim(Dim::speed()), "metres per second");
  EXPECT_EQ(describe_dim(Dim::none()), "a plain number");
  EXPECT_EQ(describe_dim(Dim::length().pow(3)), "m^3");
  EXPECT_EQ(dim_kind(Dim::time()), "time");
  EXPECT_EQ(si_symbol(Dim::angular_rate()), "rad/s");
  EXPECT_EQ(example_quantity(Dim::time(), 12), "12 s");
  EXPECT_EQ(si_symbol(Dim::mass() * Dim::length() / Dim::time().pow(2)), "m*kg/s^2");
}

}  // namespace
}  // namespace crazysim::dsl
