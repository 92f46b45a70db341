#include "firmware/controller/controller_pid.h"

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kAttitudeDt = 1.0f / kAttitudeRateHz;

bool same_mode(const decltype(setpoint_t::mode)& a, const decltype(setpoint_t::mode)& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.roll == b.roll && a.pitch == b.pitch &&
         a.yaw == b.yaw && a.quat == b.quat;
}
}  // namespace

// controllerPidInit: the attitude loops are initialised once (later calls change nothing),
// the position loops afresh; the targets and the last setpoint mode are kept.
void ControllerPid::init() {
  attitude.init();
  position.init();
}

// controllerPidReinitialize: every loop restarted from the state, the position loops' D
// filters too, the roll and pitch targets at the current attitude (the yaw target is left).
void ControllerPid::reinitialize(const state_t* state) {
  position.reset_all(state->position.x, state->position.y, state->position.z);
  position.reset_filters();
  attitude.reset_all(state->attitude.roll, state->attitude.pitch, state->attitude.yaw);
  attitudeDesired.roll = state->attitude.roll;
  attitudeDesired.pitch = state->attitude.pitch;
}

void ControllerPid::update(control_t* control, setpoint_t* setpoint, const sensorData_t* sensors,
                           const state_t* state, std::uint32_t tick) {
  control->controlMode = controlModeLegacy;

  // A change of setpoint mode (the first setpoint included) starts the loops afresh from
  // the state, so no integral built up under one mode kicks the next one.
  if (!same_mode(setpoint->mode, last_mode_)) {
    last_mode_ = setpoint->mode;
    reinitialize(state);
  }

  if (rate_do_execute(kAttitudeRateHz, tick)) {
    if (setpoint->mode.yaw == modeVelocity) {
      attitudeDesired.yaw =
          cap_angle_deg(attitudeDesired.yaw + setpoint->attitudeRate.yaw * kAttitudeDt);
      const float max_delta = attitude.yaw_max_delta();
      if (max_delta != 0.0f) {
        const float delta = cap_angle_deg(attitudeDesired.yaw - state->attitude.yaw);
        if (delta > max_delta) {
          attitudeDesired.yaw = state->attitude.yaw + max_delta;
        } else if (delta < -max_delta) {
          attitudeDesired.yaw = state->attitude.yaw - max_delta;
        }
      }
    } else if (setpoint->mode.yaw == modeAbs) {
      attitudeDesired.yaw = setpoint->attitude.yaw;
    } else if (setpoint->mode.quat == modeAbs) {
      const auto& q = setpoint->attitudeQuaternion;
      attitudeDesired.yaw = degrees(quat_to_rpy(q.x, q.y, q.z, q.w).z);
    }
    attitudeDesired.yaw = cap_angle_deg(attitudeDesired.yaw);
  }

  if (rate_do_execute(kPositionRateHz, tick)) {
    position.position_controller(&actuatorThrust, &attitudeDesired, setpoint, state);
  }

  if (rate_do_execute(kAttitudeRateHz, tick)) {
    if (setpoint->mode.z == modeDisable) actuatorThrust = setpoint->thrust;
    if (setpoint->mode.x == modeDisable || setpoint->mode.y == modeDisable) {
      attitudeDesired.roll = setpoint->attitude.roll;
      attitudeDesired.pitch = setpoint->attitude.pitch;
    }

    attitude.correct_attitude(state->attitude.roll, state->attitude.pitch, state->attitude.yaw,
                              attitudeDesired.roll, attitudeDesired.pitch, attitudeDesired.yaw,
                              &rateDesired.roll, &rateDesired.pitch, &rateDesired.yaw);

    // Rate mode on roll/pitch: the setpoint's rate replaces the attitude loop's output (the
    // loop itself ran and integrated, as there).
    if (setpoint->mode.roll == modeVelocity) rateDesired.roll = setpoint->attitudeRate.roll;
    if (setpoint->mode.pitch == modeVelocity) rateDesired.pitch = setpoint->attitudeRate.pitch;

    // Legacy frame: the pitch rate is measured with the sign of -gyro.y.
    attitude.correct_rate(sensors->gyro.x, -sensors->gyro.y, sensors->gyro.z, rateDesired.roll,
                          rateDesired.pitch, rateDesired.yaw);
    attitude.actuator_output(&control->roll, &control->pitch, &control->yaw);
    control->yaw = static_cast<std::int16_t>(-control->yaw);

    cmd_thrust = control->thrust;
    cmd_roll = control->roll;
    cmd_pitch = control->pitch;
    cmd_yaw = control->yaw;
    r_roll = radians(sensors->gyro.x);
    r_pitch = -radians(sensors->gyro.y);
    r_yaw = radians(sensors->gyro.z);
    accelz = sensors->acc.z;
  }

  control->thrust = actuatorThrust;

  if (control->thrust == 0) {
    control->thrust = 0;
    control->roll = 0;
    control->pitch = 0;
    control->yaw = 0;
    cmd_thrust = control->thrust;
    cmd_roll = control->roll;
    cmd_pitch = control->pitch;
    cmd_yaw = control->yaw;
    reinitialize(state);
    // Rate-controlled yaw starts from the current heading.
    attitudeDesired.yaw = state->attitude.yaw;
  }
}

void ControllerPid::register_params(Registry& r) {
  attitude.register_params(r);
  position.register_params(r);
  const char* g = "controller";
  r.log_float(g, "cmd_thrust", &cmd_thrust);
  r.log_float(g, "cmd_roll", &cmd_roll);
  r.log_float(g, "cmd_pitch", &cmd_pitch);
  r.log_float(g, "cmd_yaw", &cmd_yaw);
  r.log_float(g, "r_roll", &r_roll);
  r.log_float(g, "r_pitch", &r_pitch);
  r.log_float(g, "r_yaw", &r_yaw);
  r.log_float(g, "accelz", &accelz);
  r.log_float(g, "actuatorThrust", &actuatorThrust);
  r.log_float(g, "roll", &attitudeDesired.roll);
  r.log_float(g, "pitch", &attitudeDesired.pitch);
  r.log_float(g, "yaw", &attitudeDesired.yaw);
  r.log_float(g, "rollRate", &rateDesired.roll);
  r.log_float(g, "pitchRate", &rateDesired.pitch);
  r.log_float(g, "yawRate", &rateDesired.yaw);
}

}  // namespace crazysim::fw
