/* crazysim example app: an out-of-tree estimator written from scratch (no call into the
 * built-in Kalman filter), for a drone flown on motion capture. Every tick it drains
 * estimatorDequeue: the IMU sample (gyroscope, accelerometer) predicts, a motion-capture
 * pose (EXT_POSE, 100 Hz) corrects.
 *   attitude: q integrated with the gyro, pulled toward the measured quaternion by kQuat
 *   position: p, v predicted with the accelerometer rotated into the world, minus gravity;
 *             an alpha-beta correction by the position error at each pose
 * CONFIG_ESTIMATOR_OOT=y makes it the drone's estimator from boot on (stabilizer.estimator
 * reads 4). Gains are params (`mocapEst.*`); the innovation is a log. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "estimator.h"
#include "log.h"
#include "math3d.h"
#include "param.h"

static const float kGravity = 9.81f; /* m/s^2 */
static const float kDt = 0.001f;     /* s: the estimator runs every tick */

static float alpha = 0.2f; /* position correction per pose */
static float beta = 2.0f;  /* velocity correction per pose, 1/s */
static float kQuat = 0.1f; /* attitude correction per pose */

static bool initialized;
static struct vec pos, vel;
static struct quat att;
static float innovation; /* m: the last pose's position error */
static uint32_t poses;

void estimatorOutOfTreeInit(void) {
  initialized = false;
  pos = vzero();
  vel = vzero();
  att = qeye();
  poses = 0;
}

bool estimatorOutOfTreeTest(void) { return true; }

static void correct(const poseMeasurement_t* m) {
  const struct vec p = mkvec(m->pos[0], m->pos[1], m->pos[2]);
  const struct quat q = mkquat(m->quat.x, m->quat.y, m->quat.z, m->quat.w);
  poses++;
  if (!initialized) {
    pos = p;
    vel = vzero();
    att = qnormalize(q);
    initialized = true;
    return;
  }
  const struct vec e = vsub(p, pos);
  innovation = vmag(e);
  pos = vadd(pos, vscl(alpha, e));
  vel = vadd(vel, vscl(beta, e));
  att = qnlerp(att, qdot(att, q) < 0 ? qneg(q) : q, kQuat);
}

void estimatorOutOfTree(state_t* state, const stabilizerStep_t tick) {
  struct vec gyro = vzero(), acc = mkvec(0, 0, 1); /* rad/s; g */
  measurement_t m;
  while (estimatorDequeue(&m)) {
    switch (m.type) {
      case MeasurementTypeGyroscope:
        gyro = mkvec(radians(m.data.gyroscope.gyro.x), radians(m.data.gyroscope.gyro.y),
                     radians(m.data.gyroscope.gyro.z));
        break;
      case MeasurementTypeAcceleration:
        acc =
            mkvec(m.data.acceleration.acc.x, m.data.acceleration.acc.y, m.data.acceleration.acc.z);
        break;
      case MeasurementTypePose:
        correct(&m.data.pose);
        break;
      default:
        break; /* this estimator fuses motion capture only */
    }
  }
  if (!initialized) return; /* no pose yet: nothing to say */

  /* Predict: attitude by the gyro, then position and velocity by the acceleration. */
  att = qnormalize(quat_gyro_update(att, gyro, kDt)); /* first order: renormalised */
  const struct mat33 R = quat2rotmat(att);
  struct vec aWorld = vscl(kGravity, mvmul(R, acc)); /* m/s^2, with gravity's reaction */
  aWorld.z -= kGravity;
  pos = vadd(pos, vadd(vscl(kDt, vel), vscl(0.5f * kDt * kDt, aWorld)));
  vel = vadd(vel, vscl(kDt, aWorld));

  /* The state as the firmware's estimators write it (legacy pitch sign, degrees). */
  state->position.timestamp = tick;
  state->position.x = pos.x;
  state->position.y = pos.y;
  state->position.z = pos.z;
  state->velocity.timestamp = tick;
  state->velocity.x = vel.x;
  state->velocity.y = vel.y;
  state->velocity.z = vel.z;
  state->acc.timestamp = tick;
  state->acc.x = aWorld.x / kGravity;
  state->acc.y = aWorld.y / kGravity;
  state->acc.z = aWorld.z / kGravity;
  const struct vec rpy = quat2rpy(att);
  state->attitude.timestamp = tick;
  state->attitude.roll = degrees(rpy.x);
  state->attitude.pitch = -degrees(rpy.y);
  state->attitude.yaw = degrees(rpy.z);
  state->attitudeQuaternion.x = att.x;
  state->attitudeQuaternion.y = att.y;
  state->attitudeQuaternion.z = att.z;
  state->attitudeQuaternion.w = att.w;
}

PARAM_GROUP_START(mocapEst)
PARAM_ADD(PARAM_FLOAT, alpha, &alpha)
PARAM_ADD(PARAM_FLOAT, beta, &beta)
PARAM_ADD(PARAM_FLOAT, kQuat, &kQuat)
PARAM_GROUP_STOP(mocapEst)

LOG_GROUP_START(mocapEst)
LOG_ADD(LOG_FLOAT, innovation, &innovation)
LOG_ADD(LOG_UINT32, poses, &poses)
LOG_GROUP_STOP(mocapEst)
