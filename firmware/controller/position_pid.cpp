#include "firmware/controller/position_pid.h"

#include <cmath>
#include <string>

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kDt = 1.0f / kPositionRateHz;

void set_gains(PidObject& p, float kp, float ki, float kd) {
  p.kp = kp;
  p.ki = ki;
  p.kd = kd;
  p.kff = 0;
}

float run_pid(float input, PidObject& pid, float setpoint) {
  pid.desired = setpoint;
  return pid_update(pid, input, false);
}
}  // namespace

PositionPid::PositionPid() {
  set_gains(pidX, 2.0f, 0.0f, 0.0f);
  set_gains(pidY, 2.0f, 0.0f, 0.0f);
  set_gains(pidZ, 2.0f, 0.5f, 0.0f);
  set_gains(pidVX, 25.0f, 1.0f, 0.0f);
  set_gains(pidVY, 25.0f, 1.0f, 0.0f);
  set_gains(pidVZ, 25.0f, 15.0f, 0.0f);
  init();
}

void PositionPid::init() {
  auto reinit = [](PidObject& p, float cutoff, bool filt) {
    pid_init(p, p.desired, p.kp, p.ki, p.kd, p.kff, kDt, kPositionRateHz, cutoff, filt);
  };
  reinit(pidX, posFiltCutoff, posFiltEnable);
  reinit(pidY, posFiltCutoff, posFiltEnable);
  reinit(pidZ, posZFiltCutoff, posFiltEnable);
  reinit(pidVX, velFiltCutoff, velFiltEnable);
  reinit(pidVY, velFiltCutoff, velFiltEnable);
  reinit(pidVZ, velZFiltCutoff, velFiltEnable);
  pidX.outputLimit = xVelMax * velMaxOverhead;
  pidY.outputLimit = yVelMax * velMaxOverhead;
  // The ROS landing detector trips prematurely below 0.5 m/s.
  pidZ.outputLimit = std::fmax(zVelMax, 0.5f) * velMaxOverhead;
  pidVX.outputLimit = pLimit * rpLimitOverhead;
  pidVY.outputLimit = rLimit * rpLimitOverhead;
  pidVZ.outputLimit = 65535.0f / 2.0f / thrustScale;
}

// The yaw's cosine and sine as position_controller_pid.c takes them (yaw * pi / 180, in
// that order: not radians()' yaw * (pi / 180), which rounds differently).
namespace {
float yaw_rad(float yaw_deg) { return yaw_deg * kPi / 180.0f; }
}  // namespace

void PositionPid::position_controller(float* thrust, attitude_t* attitude,
                                      const setpoint_t* setpoint, const state_t* state) {
  pidX.outputLimit = xVelMax * velMaxOverhead;
  pidY.outputLimit = yVelMax * velMaxOverhead;
  pidZ.outputLimit = std::fmax(zVelMax, 0.5f) * velMaxOverhead;

  const float cosyaw = std::cos(yaw_rad(state->attitude.yaw));
  const float sinyaw = std::sin(yaw_rad(state->attitude.yaw));

  const float setp_body_x = setpoint->position.x * cosyaw + setpoint->position.y * sinyaw;
  const float setp_body_y = -setpoint->position.x * sinyaw + setpoint->position.y * cosyaw;
  bodyX = state->position.x * cosyaw + state->position.y * sinyaw;
  bodyY = -state->position.x * sinyaw + state->position.y * cosyaw;

  const float globalvx = setpoint->velocity.x;
  const float globalvy = setpoint->velocity.y;

  Axis3f velocity{setpoint->velocity.x, setpoint->velocity.y, setpoint->velocity.z};
  if (setpoint->mode.x == modeAbs) {
    velocity.x = run_pid(bodyX, pidX, setp_body_x);
  } else if (!setpoint->velocity_body) {
    velocity.x = globalvx * cosyaw + globalvy * sinyaw;
  }
  if (setpoint->mode.y == modeAbs) {
    velocity.y = run_pid(bodyY, pidY, setp_body_y);
  } else if (!setpoint->velocity_body) {
    velocity.y = globalvy * cosyaw - globalvx * sinyaw;
  }
  if (setpoint->mode.z == modeAbs) {
    velocity.z = run_pid(state->position.z, pidZ, setpoint->position.z);
  }
  velocity_controller(thrust, attitude, &velocity, state);
}

void PositionPid::velocity_controller(float* thrust, attitude_t* attitude,
                                      const Axis3f* setpoint_velocity, const state_t* state) {
  pidVX.outputLimit = pLimit * rpLimitOverhead;
  pidVY.outputLimit = rLimit * rpLimitOverhead;
  pidVZ.outputLimit = 65535.0f / 2.0f / thrustScale;

  const float cosyaw = std::cos(yaw_rad(state->attitude.yaw));
  const float sinyaw = std::sin(yaw_rad(state->attitude.yaw));
  bodyVX = state->velocity.x * cosyaw + state->velocity.y * sinyaw;
  bodyVY = -state->velocity.x * sinyaw + state->velocity.y * cosyaw;

  // Legacy pitch sign: a positive body-x velocity error asks for nose down = negative pitch.
  attitude->pitch = -run_pid(bodyVX, pidVX, setpoint_velocity->x);
  attitude->roll = -run_pid(bodyVY, pidVY, setpoint_velocity->y);
  attitude->roll = constrain(attitude->roll, -rLimit, rLimit);
  attitude->pitch = constrain(attitude->pitch, -pLimit, pLimit);

  const float thrust_raw = run_pid(state->velocity.z, pidVZ, setpoint_velocity->z);
  *thrust = thrust_raw * thrustScale + thrustBase;
  if (*thrust < thrustMin) *thrust = thrustMin;
  *thrust = constrain(*thrust, 0.0f, 65535.0f);
}

void PositionPid::reset_all(float x_actual, float y_actual, float z_actual) {
  pid_reset(pidX, x_actual);
  pid_reset(pidY, y_actual);
  pid_reset(pidZ, z_actual);
  pid_reset(pidVX, 0);
  pid_reset(pidVY, 0);
  pid_reset(pidVZ, 0);
}

void PositionPid::reset_filters() {
  pid_filter_reset(pidX, kPositionRateHz, posFiltCutoff, posFiltEnable);
  pid_filter_reset(pidY, kPositionRateHz, posFiltCutoff, posFiltEnable);
  pid_filter_reset(pidZ, kPositionRateHz, posZFiltCutoff, posFiltEnable);
  pid_filter_reset(pidVX, kPositionRateHz, velFiltCutoff, velFiltEnable);
  pid_filter_reset(pidVY, kPositionRateHz, velFiltCutoff, velFiltEnable);
  pid_filter_reset(pidVZ, kPositionRateHz, velZFiltCutoff, velFiltEnable);
}

void PositionPid::register_params(Registry& r) {
  const char* g = "velCtlPid";
  r.param_float(g, "vxKp", &pidVX.kp, kParamPersistent);
  r.param_float(g, "vxKi", &pidVX.ki, kParamPersistent);
  r.param_float(g, "vxKd", &pidVX.kd, kParamPersistent);
  r.param_float(g, "vxKFF", &pidVX.kff, kParamPersistent);
  r.param_float(g, "vyKp", &pidVY.kp, kParamPersistent);
  r.param_float(g, "vyKi", &pidVY.ki, kParamPersistent);
  r.param_float(g, "vyKd", &pidVY.kd, kParamPersistent);
  r.param_float(g, "vyKFF", &pidVY.kff, kParamPersistent);
  r.param_float(g, "vzKp", &pidVZ.kp, kParamPersistent);
  r.param_float(g, "vzKi", &pidVZ.ki, kParamPersistent);
  r.param_float(g, "vzKd", &pidVZ.kd, kParamPersistent);
  r.param_float(g, "vzKFF", &pidVZ.kff, kParamPersistent);

  g = "posCtlPid";
  r.param_float(g, "xKp", &pidX.kp, kParamPersistent);
  r.param_float(g, "xKi", &pidX.ki, kParamPersistent);
  r.param_float(g, "xKd", &pidX.kd, kParamPersistent);
  r.param_float(g, "xKff", &pidX.kff, kParamPersistent);
  r.param_float(g, "yKp", &pidY.kp, kParamPersistent);
  r.param_float(g, "yKi", &pidY.ki, kParamPersistent);
  r.param_float(g, "yKd", &pidY.kd, kParamPersistent);
  r.param_float(g, "yKff", &pidY.kff, kParamPersistent);
  r.param_float(g, "zKp", &pidZ.kp, kParamPersistent);
  r.param_float(g, "zKi", &pidZ.ki, kParamPersistent);
  r.param_float(g, "zKd", &pidZ.kd, kParamPersistent);
  r.param_float(g, "zKff", &pidZ.kff, kParamPersistent);
  r.add_param(g, "thrustBase", VarType::Uint16, &thrustBase, kParamPersistent);
  r.add_param(g, "thrustMin", VarType::Uint16, &thrustMin, kParamPersistent);
  r.param_float(g, "rLimit", &rLimit, kParamPersistent);
  r.param_float(g, "pLimit", &pLimit, kParamPersistent);
  r.param_float(g, "xVelMax", &xVelMax, kParamPersistent);
  r.param_float(g, "yVelMax", &yVelMax, kParamPersistent);
  r.param_float(g, "zVelMax", &zVelMax, kParamPersistent);

  g = "posCtl";
  // The PID terms, as position_controller_pid.c logs them (posCtl.Xp ... VZff).
  const PidObject* pids[] = {&pidX, &pidY, &pidZ, &pidVX, &pidVY, &pidVZ};
  const char* const axes[] = {"X", "Y", "Z", "VX", "VY", "VZ"};
  const char* const terms[] = {"p", "i", "d", "ff"};
  for (int i = 0; i < 6; ++i) {
    const float* out[] = {&pids[i]->outP, &pids[i]->outI, &pids[i]->outD, &pids[i]->outFF};
    for (int k = 0; k < 4; ++k) {
      const std::string name = std::string(axes[i]) + terms[k];
      r.log_float("posCtl", name.c_str(), out[k]);
    }
  }
  // The loops' targets as the real ones log them: the PIDs' desired values, so x and y in
  // the yaw-aligned body frame, and held while an axis is not in position mode.
  r.log_float(g, "targetVX", &pidVX.desired);
  r.log_float(g, "targetVY", &pidVY.desired);
  r.log_float(g, "targetVZ", &pidVZ.desired);
  r.log_float(g, "targetX", &pidX.desired);
  r.log_float(g, "targetY", &pidY.desired);
  r.log_float(g, "targetZ", &pidZ.desired);
  r.log_float(g, "bodyVX", &bodyVX).describe("m/s", "PID position loop: velocity x, yaw-aligned");
  r.log_float(g, "bodyVY", &bodyVY).describe("m/s", "PID position loop: velocity y, yaw-aligned");
  r.log_float(g, "bodyX", &bodyX).describe("m", "PID position loop: position x, yaw-aligned");
  r.log_float(g, "bodyY", &bodyY).describe("m", "PID position loop: position y, yaw-aligned");
}

}  // namespace crazysim::fw
