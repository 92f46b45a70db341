// Shared by the controllers' tests: a controller's params with the real firmware's
// defaults, and the figures of the toy flight (toy_flight.h) every controller must meet.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "firmware/crazyflie.h"
#include "tests/firmware/controller/toy_flight.h"

namespace crazysim::fw::testing {

struct ParamDefault {
  const char* name;
  double value;  // in the firmware's unit
};

// Every name is served and reads its default (within `tolerance`).
inline void expect_param_defaults(const Crazyflie& cf, std::initializer_list<ParamDefault> params,
                                  double tolerance) {
  for (const ParamDefault& p : params) {
    ASSERT_TRUE(cf.param(p.name).has_value()) << p.name;
    EXPECT_NEAR(*cf.param(p.name), p.value, tolerance) << p.name;
  }
}

// The toy flight ran `controller`, held 1 m (and (0, 0)) within `hold_tolerance_m`, reached
// the go_to target within `goto_tolerance_m`, landed and stopped its motors.
inline void expect_flies_toy_plan(const ToyFlight& f, const std::string& controller,
                                  double hold_tolerance_m, double goto_tolerance_m) {
  EXPECT_EQ(f.controller, controller);
  EXPECT_GT(f.hold_z_lo, 1 - hold_tolerance_m);
  EXPECT_LT(f.hold_z_hi, 1 + hold_tolerance_m);
  EXPECT_LT(f.hold_xy_max, hold_tolerance_m);
  EXPECT_LT(f.goto_err_m, goto_tolerance_m);
  EXPECT_LT(f.landed_z_m, 0.03);
  EXPECT_TRUE(f.motors_off);
}

}  // namespace crazysim::fw::testing
