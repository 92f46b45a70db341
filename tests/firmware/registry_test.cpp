#include "firmware/registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace crazysim::fw {
namespace {

// The reference: a value can be written to an integer variable when converting it to the
// type and back gives the value itself (checked in long double, wide enough for every
// type here); to a float when it is finite and the float it rounds to is finite.
template <typename T>
bool fits_integer(double v) {
  if (!std::isfinite(v) || std::fabs(v) > 1e12) return false;
  const long double x = v;
  const auto as_int = static_cast<long long>(x);
  if (static_cast<long double>(as_int) != x) return false;  // not a whole number
  return static_cast<long long>(static_cast<T>(as_int)) == as_int;
}

bool writable_reference(VarType t, double v) {
  switch (t) {
    case VarType::Uint8:
      return fits_integer<std::uint8_t>(v);
    case VarType::Uint16:
      return fits_integer<std::uint16_t>(v);
    case VarType::Uint32:
      return fits_integer<std::uint32_t>(v);
    case VarType::Int8:
      return fits_integer<std::int8_t>(v);
    case VarType::Int16:
      return fits_integer<std::int16_t>(v);
    case VarType::Int32:
      return fits_integer<std::int32_t>(v);
    case VarType::Float:
      return std::isfinite(v) && std::isfinite(static_cast<float>(v)) &&
             std::fabs(v) <= std::numeric_limits<float>::max();
  }
  return false;
}

constexpr VarType kTypes[] = {VarType::Uint8, VarType::Uint16, VarType::Uint32, VarType::Int8,
                              VarType::Int16, VarType::Int32,  VarType::Float};

TEST(VarValueProblem, AgreesWithTheRoundTripReferenceOnEdgesAndRandomValues) {
  std::vector<double> values = {0,
                                -0.0,
                                1,
                                -1,
                                0.5,
                                -0.5,
                                127,
                                128,
                                -128,
                                -129,
                                255,
                                256,
                                32767,
                                32768,
                                -32768,
                                -32769,
                                65535,
                                65536,
                                2147483647.0,
                                2147483648.0,
                                -2147483648.0,
                                -2147483649.0,
                                4294967295.0,
                                4294967296.0,
                                1e40,
                                -1e40,
                                3.4028234663852886e38,
                                3.4028235677973366e38,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                1e-300,
                                255.0000001};
  std::mt19937_64 rng(20261225);
  std::uniform_int_distribution<int> exponent(-3, 12);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::pow(10.0, exponent(rng));
    double v = unit(rng) * scale;
    if (i % 2) v = std::round(v);  // half of them whole numbers, near every type's range
    values.push_back(v);
  }
  for (VarType t : kTypes)
    for (double v : values)
      EXPECT_EQ(var_value_problem(t, v).empty(), writable_reference(t, v))
          << var_type_name(t) << " " << v << ": " << var_value_problem(t, v);
}

TEST(VarValueProblem, SaysWhyInTheTypesOwnTerms) {
  EXPECT_EQ(var_value_problem(VarType::Uint8, 300), "300 does not fit a uint8_t (0 .. 255)");
  EXPECT_EQ(var_value_problem(VarType::Int8, -129), "-129 does not fit a int8_t (-128 .. 127)");
  EXPECT_EQ(var_value_problem(VarType::Uint16, 2.5),
            "2.5 is not a whole number, and the param is a uint16_t");
  EXPECT_EQ(var_value_problem(VarType::Float, 1e40), "1e+40 does not fit a float");
  EXPECT_EQ(var_value_problem(VarType::Float, std::nan("")),
            "nan is not a number a param can hold");
  EXPECT_EQ(var_value_problem(VarType::Float, 0.1), "");
  EXPECT_EQ(var_value_problem(VarType::Uint32, 4294967295.0), "");
}

}  // namespace
}  // namespace crazysim::fw
