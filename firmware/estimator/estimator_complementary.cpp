#include "firmware/estimator/estimator_complementary.h"

#include <cstdint>
#include <limits>

#include "firmware/rate.h"

namespace crazysim::fw {

namespace {
constexpr float kAttitudeDt = 1.0f / kRate250Hz;
constexpr float kPosDt = 1.0f / kRate100Hz;
}  // namespace

void EstimatorComplementary::init() {
  sensfusion.init();
  altitude.init();
  has_tof_ = false;
}

void EstimatorComplementary::update(state_t* state, const sensorData_t& sensors,
                                    MeasurementQueue& queue, bool /*flying*/, std::uint32_t tick) {
  // Keep the latest range; positions, poses and flow are of no use here.
  Measurement m;
  while (queue.pop(&m)) {
    if (m.type == MeasurementType::Tof) {
      tof_m_ = m.distance;
      tof_ms_ = m.timestamp_ms;
      has_tof_ = true;
    }
  }
  const Axis3f& g = sensors.gyro;
  const Axis3f& a = sensors.acc;
  if (rate_do_execute(kRate250Hz, tick)) {
    sensfusion.update_q(g.x, g.y, g.z, a.x, a.y, a.z, kAttitudeDt);
    sensfusion.euler_rpy(&state->attitude.roll, &state->attitude.pitch, &state->attitude.yaw);
    sensfusion.quaternion(&state->attitudeQuaternion.x, &state->attitudeQuaternion.y,
                          &state->attitudeQuaternion.z, &state->attitudeQuaternion.w);
    state->acc.z = sensfusion.acc_z_without_gravity(a.x, a.y, a.z);
    altitude.update_velocity(state->acc.z, kAttitudeDt);
  }
  if (rate_do_execute(kRate100Hz, tick)) {
    // Tick and ms coincide: the loop runs at 1 kHz from tick 1.
    const std::uint32_t now_ms = tick - 1;
    const std::uint32_t age =
        has_tof_ ? now_ms - tof_ms_ : std::numeric_limits<std::uint32_t>::max();
    altitude.estimate(state, sensors.baro.asl, tof_m_, age, kPosDt);
  }
}

void EstimatorComplementary::register_params(Registry& r) {
  sensfusion.register_params(r);
  altitude.register_params(r);
}

}  // namespace crazysim::fw
