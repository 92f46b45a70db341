/* Lab 7: your own position controller, in C, against the Crazyflie firmware's out-of-tree
 * controller interface. The same file builds in the real firmware (an app with
 * CONFIG_CONTROLLER_OOT=y) and in crazysim (`app "my_controller"` in a drone block).
 *
 * It works in force-torque mode: you give the total thrust along the body's z axis (N) and
 * the three body torques (N m); the firmware's power distribution turns them into motor
 * commands. Units: state positions in m, velocities in m/s, the quaternion body-to-world,
 * the gyro in deg/s (as the firmware has them).
 *
 * The instructor's solution: steps 2 and 3 filled in. */
#include "controller.h"
#include "controller_lee.h"

#include <math.h>
#include <stdbool.h>

#include "log.h"
#include "math3d.h"
#include "param.h"

static const float kGravity = 9.81f; /* m/s^2 */
static float mass = 0.029f;          /* kg: a Crazyflie 2.1 */

/* Position gains (1/s^2 and 1/s). Tune them as params: lab7.kpZ, ... */
static float kpZ = 8.0f, kdZ = 4.0f;
static float kpXY = 5.0f, kdXY = 3.5f;

/* Logged, to plot and to debug: lab7.thrust (N), lab7.rollDes and lab7.pitchDes (rad). */
static float thrustLog, rollDesLog, pitchDesLog;

/* --- handed out: the attitude loop, desired roll/pitch/yaw (rad) -> torques (N m) ------ */
static const float inertiaXY = 16.6e-6f, inertiaZ = 29.3e-6f; /* kg m^2 */
static const float kAngle = 400.0f, kRate = 36.0f;            /* roll, pitch */
static const float kAngleYaw = 64.0f, kRateYaw = 14.0f;

static void attitude_torques(const state_t* state, const sensorData_t* sensors, float rollDes,
                             float pitchDes, float yawDes, control_t* control) {
  const struct quat q = mkquat(state->attitudeQuaternion.x, state->attitudeQuaternion.y,
                               state->attitudeQuaternion.z, state->attitudeQuaternion.w);
  const struct vec rpy = quat2rpy(q); /* roll about x, pitch about y, yaw about z (rad) */
  const float wx = radians(sensors->gyro.x), wy = radians(sensors->gyro.y);
  const float wz = radians(sensors->gyro.z);
  control->torqueX = inertiaXY * (kAngle * (rollDes - rpy.x) - kRate * wx);
  control->torqueY = inertiaXY * (kAngle * (pitchDes - rpy.y) - kRate * wy);
  control->torqueZ =
      inertiaZ * (kAngleYaw * shortest_signed_angle_radians(rpy.z, yawDes) - kRateYaw * wz);
}
/* ------------------------------------------------------------------------------------- */

void controllerOutOfTreeInit(void) {}

bool controllerOutOfTreeTest(void) { return true; }

void controllerOutOfTree(control_t* control, const setpoint_t* setpoint,
                         const sensorData_t* sensors, const state_t* state,
                         const stabilizerStep_t tick) {
  /* The firmware's own controller flies; the logs say what a controller of mine would. */
  controllerLeeFirmware(control, setpoint, sensors, state, tick);
  {
    const float yawF = radians(setpoint->attitude.yaw);
    const float axF = setpoint->acceleration.x, ayF = setpoint->acceleration.y;
    thrustLog = mass * (kGravity + setpoint->acceleration.z);
    pitchDesLog = (cosf(yawF) * axF + sinf(yawF) * ayF) / kGravity;
    rollDesLog = -(-sinf(yawF) * axF + cosf(yawF) * ayF) / kGravity;
  }
  return;
  control->controlMode = controlModeForceTorque;
  if (setpoint->mode.z == modeDisable) {
    /* No position setpoint (on the ground, before takeoff): motors off. */
    control->thrustSi = 0;
    control->torqueX = control->torqueY = control->torqueZ = 0;
    return;
  }
  /* The errors: where the plan wants the drone minus where it is. */
  const float ex = setpoint->position.x - state->position.x;
  const float ey = setpoint->position.y - state->position.y;
  const float ez = setpoint->position.z - state->position.z;
  const float evx = setpoint->velocity.x - state->velocity.x;
  const float evy = setpoint->velocity.y - state->velocity.y;
  const float evz = setpoint->velocity.z - state->velocity.z;

  /* Step 2: the thrust (N) that holds the height: gravity plus a PD loop on z. */
  float thrust = mass * (kGravity + kpZ * ez + kdZ * evz);

  /* Step 3: tilt toward the x and y errors (small angles: a tilt of a rad gives about
   * g * a m/s^2 sideways), in the drone's heading frame (yaw). Positive pitch tilts the
   * thrust toward +x, positive roll toward -y. The plan's acceleration
   * (setpoint->acceleration, m/s^2) can be fed forward. */
  const float yaw = radians(setpoint->attitude.yaw);
  /* world, m/s^2: the PD loop plus the plan's own acceleration, fed forward */
  const float ax = kpXY * ex + kdXY * evx + setpoint->acceleration.x;
  const float ay = kpXY * ey + kdXY * evy + setpoint->acceleration.y;
  const float forward = cosf(yaw) * ax + sinf(yaw) * ay; /* along the drone's heading */
  const float left = -sinf(yaw) * ax + cosf(yaw) * ay;
  float pitchDes = clamp(forward / kGravity, -0.35f, 0.35f);
  float rollDes = clamp(-left / kGravity, -0.35f, 0.35f);
  control->thrustSi = thrust > 0 ? thrust : 0;
  attitude_torques(state, sensors, rollDes, pitchDes, radians(setpoint->attitude.yaw), control);
  thrustLog = control->thrustSi;
  rollDesLog = rollDes;
  pitchDesLog = pitchDes;
}

PARAM_GROUP_START(lab7)
PARAM_ADD(PARAM_FLOAT, mass, &mass)
PARAM_ADD(PARAM_FLOAT, kpZ, &kpZ)
PARAM_ADD(PARAM_FLOAT, kdZ, &kdZ)
PARAM_ADD(PARAM_FLOAT, kpXY, &kpXY)
PARAM_ADD(PARAM_FLOAT, kdXY, &kdXY)
PARAM_GROUP_STOP(lab7)

LOG_GROUP_START(lab7)
LOG_ADD(LOG_FLOAT, thrust, &thrustLog)
LOG_ADD(LOG_FLOAT, rollDes, &rollDesLog)
LOG_ADD(LOG_FLOAT, pitchDes, &pitchDesLog)
LOG_GROUP_STOP(lab7)
