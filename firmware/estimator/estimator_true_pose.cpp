#include "firmware/estimator/estimator_true_pose.h"

#include "firmware/math_util.h"

namespace crazysim::fw {

void EstimatorTruePose::update(state_t* state, const sensorData_t& sensors, MeasurementQueue& queue,
                               bool flying, std::uint32_t tick) {
  queue.clear();  // perfect positioning: measurements are not needed
  const float qx = pose_.quat[0], qy = pose_.quat[1], qz = pose_.quat[2], qw = pose_.quat[3];
  state->position.x = pose_.pos_m[0];
  state->position.y = pose_.pos_m[1];
  state->position.z = pose_.pos_m[2];
  state->velocity.x = pose_.vel_mps[0];
  state->velocity.y = pose_.vel_mps[1];
  state->velocity.z = pose_.vel_mps[2];
  state->attitudeQuaternion.x = qx;
  state->attitudeQuaternion.y = qy;
  state->attitudeQuaternion.z = qz;
  state->attitudeQuaternion.w = qw;
  const Vec3 rpy = quat_to_rpy(qx, qy, qz, qw);
  state->attitude.roll = degrees(rpy.x);
  state->attitude.pitch = -degrees(rpy.y);  // legacy sign
  state->attitude.yaw = degrees(rpy.z);
  // World-frame acceleration in g without gravity: rotate the body specific force.
  const Vec3 a{sensors.acc.x, sensors.acc.y, sensors.acc.z};
  const float r20 = 2.0f * (qx * qz - qw * qy), r21 = 2.0f * (qy * qz + qw * qx),
              r22 = 1.0f - 2.0f * (qx * qx + qy * qy);
  const float r00 = 1.0f - 2.0f * (qy * qy + qz * qz), r01 = 2.0f * (qx * qy - qw * qz),
              r02 = 2.0f * (qx * qz + qw * qy);
  const float r10 = 2.0f * (qx * qy + qw * qz), r11 = 1.0f - 2.0f * (qx * qx + qz * qz),
              r12 = 2.0f * (qy * qz - qw * qx);
  state->acc.x = r00 * a.x + r01 * a.y + r02 * a.z;
  state->acc.y = r10 * a.x + r11 * a.y + r12 * a.z;
  state->acc.z = r20 * a.x + r21 * a.y + r22 * a.z - 1.0f;
  const std::uint32_t ts = tick;
  state->position.timestamp = state->velocity.timestamp = state->attitude.timestamp = ts;
}

}  // namespace crazysim::fw
