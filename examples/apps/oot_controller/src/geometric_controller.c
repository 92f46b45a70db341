/* crazysim example app: an out-of-tree controller written from scratch (no call into the
 * built-in PID). A geometric controller on SO(3) in force-torque mode:
 *   position loop: a_des = kp (p_ref - p) + kd (v_ref - v) + ki int(p_ref - p) + a_ref + g
 *   thrust:        F = m a_des . b3 (b3 = body z in the world)
 *   attitude:      R_des from b3_des = a_des / |a_des| and the setpoint's yaw,
 *                  e_R = vee(R_des^T R - R^T R_des) / 2, e_w = w - 0,
 *                  torque = J (-kR e_R - kw e_w)
 * Gains are params (`geo.*`) and the errors are logs (`geo.*`), so a client can tune and
 * plot it. CONFIG_CONTROLLER_OOT=y makes it the controller the drone boots with. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "controller.h"
#include "log.h"
#include "math3d.h"
#include "param.h"
#include "task.h"

#define DEBUG_MODULE "GEOCTRL"
#include "debug.h"

static const float kGravity = 9.81f;

/* Tunable: mass (kg), inertia (kg m^2), natural frequencies and damping. */
static float mass = 0.029f;
static float inertiaXY = 16.6e-6f, inertiaZ = 29.3e-6f;
static float kpXY = 6.0f, kdXY = 4.0f, kpZ = 9.0f, kdZ = 5.0f, kiZ = 3.0f;
static float kR_XY = 400.0f, kW_XY = 36.0f, kR_Z = 64.0f, kW_Z = 14.0f;

/* Logged. */
static float errPosX, errPosY, errPosZ, thrustCmd, errRX, errRY, errRZ;
static float intErrZ;
static uint32_t initCount;

void appMain() {
  DEBUG_PRINT("geometric controller ready\n");
  while (1) {
    vTaskDelay(M2T(2000));
  }
}

void controllerOutOfTreeInit(void) {
  intErrZ = 0;
  initCount++;
}

bool controllerOutOfTreeTest(void) { return true; }

static struct vec vec_of(const struct vec3_s* v) { return mkvec(v->x, v->y, v->z); }

void controllerOutOfTree(control_t* control, const setpoint_t* setpoint,
                         const sensorData_t* sensors, const state_t* state,
                         const stabilizerStep_t tick) {
  control->controlMode = controlModeForceTorque;
  if (setpoint->mode.z == modeDisable) {
    /* No position setpoint (idle, or a manual one): motors off, integrator reset. */
    control->thrustSi = 0;
    control->torqueX = control->torqueY = control->torqueZ = 0;
    intErrZ = 0;
    return;
  }
  const float dt = 1.0f / RATE_MAIN_LOOP;
  const struct vec p = vec_of(&state->position), v = vec_of(&state->velocity);
  const struct vec pRef = vec_of(&setpoint->position);
  const struct vec vRef = setpoint->mode.x == modeAbs ? vec_of(&setpoint->velocity) : vzero();
  const struct vec aRef = setpoint->mode.x == modeAbs ? vec_of(&setpoint->acceleration) : vzero();

  struct vec ep = vsub(pRef, p), ev = vsub(vRef, v);
  if (setpoint->mode.x != modeAbs) ep.x = ep.y = 0; /* altitude only */
  intErrZ = clamp(intErrZ + ep.z * dt, -0.5f, 0.5f);
  struct vec aDes = mkvec(kpXY * ep.x + kdXY * ev.x + aRef.x, kpXY * ep.y + kdXY * ev.y + aRef.y,
                          kpZ * ep.z + kdZ * ev.z + kiZ * intErrZ + aRef.z + kGravity);
  if (aDes.z < 0.2f * kGravity) aDes.z = 0.2f * kGravity; /* never ask to fall freely */

  const struct quat q = mkquat(state->attitudeQuaternion.x, state->attitudeQuaternion.y,
                               state->attitudeQuaternion.z, state->attitudeQuaternion.w);
  const struct mat33 R = quat2rotmat(q);
  const struct vec b3 = mcolumn(R, 2);
  const float thrust = mass * vdot(aDes, b3);

  /* The desired attitude: thrust along aDes, heading the setpoint's yaw. */
  const float yaw = setpoint->mode.yaw == modeAbs ? radians(setpoint->attitude.yaw)
                                                  : radians(state->attitude.yaw);
  const struct vec b3d = vnormalize(aDes);
  const struct vec b1c = mkvec(cosf(yaw), sinf(yaw), 0);
  const struct vec b2d = vnormalize(vcross(b3d, b1c));
  const struct vec b1d = vcross(b2d, b3d);
  const struct mat33 Rd = mcolumns(b1d, b2d, b3d);

  const struct mat33 E = msub(mmul(mtranspose(Rd), R), mmul(mtranspose(R), Rd));
  const struct vec eR = vscl(0.5f, mkvec(E.m[2][1], E.m[0][2], E.m[1][0]));
  const struct vec w =
      mkvec(radians(sensors->gyro.x), radians(sensors->gyro.y), radians(sensors->gyro.z));

  control->thrustSi = thrust > 0 ? thrust : 0;
  control->torqueX = inertiaXY * (-kR_XY * eR.x - kW_XY * w.x);
  control->torqueY = inertiaXY * (-kR_XY * eR.y - kW_XY * w.y);
  control->torqueZ = inertiaZ * (-kR_Z * eR.z - kW_Z * w.z);

  errPosX = ep.x;
  errPosY = ep.y;
  errPosZ = ep.z;
  thrustCmd = control->thrustSi;
  errRX = eR.x;
  errRY = eR.y;
  errRZ = eR.z;
  (void)tick;
}

PARAM_GROUP_START(geo)
PARAM_ADD(PARAM_FLOAT, mass, &mass)
PARAM_ADD(PARAM_FLOAT, kpXY, &kpXY)
PARAM_ADD(PARAM_FLOAT, kdXY, &kdXY)
PARAM_ADD(PARAM_FLOAT, kpZ, &kpZ)
PARAM_ADD(PARAM_FLOAT, kdZ, &kdZ)
PARAM_ADD(PARAM_FLOAT, kiZ, &kiZ)
PARAM_ADD(PARAM_FLOAT, kR_XY, &kR_XY)
PARAM_ADD(PARAM_FLOAT, kW_XY, &kW_XY)
PARAM_ADD(PARAM_FLOAT, kR_Z, &kR_Z)
PARAM_ADD(PARAM_FLOAT, kW_Z, &kW_Z)
PARAM_GROUP_STOP(geo)

LOG_GROUP_START(geo)
LOG_ADD(LOG_FLOAT, errPosX, &errPosX)
LOG_ADD(LOG_FLOAT, errPosY, &errPosY)
LOG_ADD(LOG_FLOAT, errPosZ, &errPosZ)
LOG_ADD(LOG_FLOAT, thrust, &thrustCmd)
LOG_ADD(LOG_FLOAT, errRX, &errRX)
LOG_ADD(LOG_FLOAT, errRY, &errRY)
LOG_ADD(LOG_FLOAT, errRZ, &errRZ)
LOG_ADD(LOG_UINT32, initCount, &initCount)
LOG_GROUP_STOP(geo)
