#include "firmware/estimator/position_estimator_altitude.h"

#include <cmath>

#include "firmware/math_util.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr std::uint32_t kMaxTofSampleAgeMs = 50;

float deadband(float v, float threshold) {
  if (std::fabs(v) < threshold) return 0.0f;
  return v > 0 ? v - threshold : v + threshold;
}
}  // namespace

void PositionEstimatorAltitude::update_velocity(float accWZ, float dt) {
  velocityZ += deadband(accWZ, vAccDeadband) * dt * kGravity;
  velocityZ *= velZAlpha;
}

void PositionEstimatorAltitude::estimate(state_t* state, float baro_asl, float tof_m,
                                         std::uint32_t tof_age_ms, float dt) {
  const bool useful = tof_age_ms <= kMaxTofSampleAgeMs;
  if (useful) surface_following_ = true;  // latches: the barometer is not used again
  if (surface_following_) {
    if (useful) {
      const float filtered = estAlphaZrange * estimatedZ + (1.0f - estAlphaZrange) * tof_m;
      estimatedZ = filtered + velocityFactor * velocityZ * dt;
    }
  } else {
    // The first barometer sample initialises the filter.
    const float filtered =
        estimatedZ == 0.0f ? baro_asl : estAlphaAsl * estimatedZ + (1.0f - estAlphaAsl) * baro_asl;
    estimatedZ = filtered + velocityFactor * velocityZ * dt;
  }
  state->position.x = 0.0f;
  state->position.y = 0.0f;
  state->position.z = estimatedZ;
  state->velocity.x = 0.0f;
  state->velocity.y = 0.0f;
  state->velocity.z = (estimatedZ - prev_estimatedZ_) / dt;
  estimatedVZ = state->velocity.z;
  prev_estimatedZ_ = estimatedZ;
}

void PositionEstimatorAltitude::register_params(Registry& r) {
  r.param_float("posEstAlt", "estAlphaAsl", &estAlphaAsl, kParamCore | kParamPersistent);
  r.param_float("posEstAlt", "estAlphaZr", &estAlphaZrange, kParamCore | kParamPersistent);
  r.param_float("posEstAlt", "velFactor", &velocityFactor, kParamPersistent);
  r.param_float("posEstAlt", "velZAlpha", &velZAlpha, kParamPersistent);
  r.param_float("posEstAlt", "vAccDeadband", &vAccDeadband, kParamCore | kParamPersistent);
  r.log_float("posEstAlt", "estimatedZ", &estimatedZ);
  r.log_float("posEstAlt", "estVZ", &estimatedVZ);
  r.log_float("posEstAlt", "velocityZ", &velocityZ);
}

}  // namespace crazysim::fw
