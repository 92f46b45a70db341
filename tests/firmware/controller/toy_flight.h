// One scripted flight on the toy quad (tests/firmware/toy_quad.h) with Kalman fed by
// motion capture (EXT_POSE at 100 Hz): take off to 1 m, hold, go_to (0.5, -0.3, 1), land.
// Returns what was measured so each controller's test states its own tolerances.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "firmware/crazyflie.h"
#include "firmware/stack.h"
#include "tests/firmware/toy_quad.h"

namespace crazysim::fw::testing {

struct ToyFlight {
  std::string controller;                    // the name the stack ran
  double hold_z_lo = 1e9, hold_z_hi = -1e9;  // m, over 2 s of hover at 1 m
  double hold_xy_max = 0;                    // m, horizontal distance from (0, 0) while holding
  double goto_err_m = 1e9;                   // m, 3D distance from (0.5, -0.3, 1) 4 s after go_to
  double landed_z_m = 1e9;
  bool motors_off = false;
};

inline ToyFlight toy_flight(int controller) {
  PlatformConfig config;
  config.estimator = BootEstimator::Kalman;
  Crazyflie cf{config};
  cf.set_param("stabilizer.controller", controller);
  ToyQuad quad;
  fly(cf, quad, 1000, 10);
  ToyFlight r;
  r.controller = cf.stack().controller().name();
  cf.receive(takeoff_or_land(7, 1.0f, 2.0f));
  fly(cf, quad, 6000, 10);
  for (int i = 0; i < 2000; ++i) {
    fly(cf, quad, 1, 10);
    r.hold_z_lo = std::min(r.hold_z_lo, quad.p[2]);
    r.hold_z_hi = std::max(r.hold_z_hi, quad.p[2]);
    r.hold_xy_max = std::max(r.hold_xy_max, std::hypot(quad.p[0], quad.p[1]));
  }
  cf.receive(go_to(0.5f, -0.3f, 1.0f, 2.0f));
  fly(cf, quad, 4000, 10);
  r.goto_err_m =
      std::sqrt((quad.p[0] - 0.5) * (quad.p[0] - 0.5) + (quad.p[1] + 0.3) * (quad.p[1] + 0.3) +
                (quad.p[2] - 1.0) * (quad.p[2] - 1.0));
  cf.receive(takeoff_or_land(8, 0.0f, 2.0f));
  fly(cf, quad, 3000, 10);
  r.landed_z_m = quad.p[2];
  r.motors_off = true;
  for (auto m : cf.motor_pwm()) r.motors_off = r.motors_off && m == 0;
  return r;
}

}  // namespace crazysim::fw::testing
