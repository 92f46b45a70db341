// The complementary estimator's altitude (position_estimator_altitude.c): vertical
// velocity from the accelerometer at 250 Hz, z at 100 Hz from the barometer until the
// first fresh ToF sample, then surface following; x = y = 0 always.
#pragma once

#include <cstdint>

#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

class Registry;

class PositionEstimatorAltitude {
 public:
  void init() { *this = PositionEstimatorAltitude{}; }
  // accWZ: vertical acceleration without gravity (g).
  void update_velocity(float accWZ, float dt);
  // tof_age_ms: age of the latest range sample (UINT32_MAX when there is none).
  void estimate(state_t* state, float baro_asl, float tof_m, std::uint32_t tof_age_ms, float dt);
  void register_params(Registry& r);

  float estimatedZ = 0;         // m
  float velocityZ = 0;          // m/s
  float estAlphaAsl = 0.9f;     // posEstAlt.estAlphaAsl: IIR weight of the estimate vs baro
  float estAlphaZrange = 0.9f;  // posEstAlt.estAlphaZr: the same vs the ToF range
  float velocityFactor = 1.0f;
  float vAccDeadband = 0.04f;  // g
  float velZAlpha = 0.995f;
  float estimatedVZ = 0;

 private:
  float prev_estimatedZ_ = 0;
  bool surface_following_ = false;
};

}  // namespace crazysim::fw
