#include "firmware/controller/attitude_pid.h"

#include <string>

#include "firmware/math_util.h"
#include "firmware/rate.h"
#include "firmware/registry.h"

namespace crazysim::fw {

namespace {
constexpr float kDt = 1.0f / kAttitudeRateHz;

std::int16_t saturate_int16(float in) {
  if (!(in == in)) return 0;  // NaN (e.g. a NaN gain written over CRTP)
  if (in > 32767.0f) return 32767;
  if (in < -32767.0f) return -32767;
  return static_cast<std::int16_t>(in);
}

void set_gains(PidObject& p, float kp, float ki, float kd, float ilimit) {
  p.kp = kp;
  p.ki = ki;
  p.kd = kd;
  p.kff = 0;
  p.iLimit = ilimit;
}
}  // namespace

AttitudePid::AttitudePid() {
  // Default gains of the Crazyflie 2.x (platform_defaults_cf2.h).
  set_gains(pidRollRate, 250.0f, 500.0f, 2.5f, 33.3f);
  set_gains(pidPitchRate, 250.0f, 500.0f, 2.5f, 33.3f);
  set_gains(pidYawRate, 120.0f, 16.7f, 0.0f, 166.7f);
  set_gains(pidRoll, 6.0f, 3.0f, 0.0f, 20.0f);
  set_gains(pidPitch, 6.0f, 3.0f, 0.0f, 20.0f);
  set_gains(pidYaw, 6.0f, 1.0f, 0.35f, 360.0f);
  init();
}

void AttitudePid::init() {
  if (initialised_) return;
  initialised_ = true;
  auto reinit = [](PidObject& p, float cutoff, bool filt) {
    const float kp = p.kp, ki = p.ki, kd = p.kd, kff = p.kff, il = p.iLimit;
    pid_init(p, 0, kp, ki, kd, kff, kDt, kAttitudeRateHz, cutoff, filt);
    p.iLimit = il;
  };
  reinit(pidRollRate, omxFiltCutoff, rateFiltEnable);
  reinit(pidPitchRate, omyFiltCutoff, rateFiltEnable);
  reinit(pidYawRate, omzFiltCutoff, rateFiltEnable);
  reinit(pidRoll, attFiltCutoff, attFiltEnable);
  reinit(pidPitch, attFiltCutoff, attFiltEnable);
  reinit(pidYaw, attFiltCutoff, attFiltEnable);
}

void AttitudePid::correct_attitude(float roll_actual, float pitch_actual, float yaw_actual,
                                   float roll_desired, float pitch_desired, float yaw_desired,
                                   float* roll_rate_desired, float* pitch_rate_desired,
                                   float* yaw_rate_desired) {
  pidRoll.desired = roll_desired;
  *roll_rate_desired = pid_update(pidRoll, roll_actual, false);
  pidPitch.desired = pitch_desired;
  *pitch_rate_desired = pid_update(pidPitch, pitch_actual, false);
  pidYaw.desired = yaw_desired;
  *yaw_rate_desired = pid_update(pidYaw, yaw_actual, true);
}

void AttitudePid::correct_rate(float roll_rate_actual, float pitch_rate_actual,
                               float yaw_rate_actual, float roll_rate_desired,
                               float pitch_rate_desired, float yaw_rate_desired) {
  pidRollRate.desired = roll_rate_desired;
  rollOutput_ = saturate_int16(pid_update(pidRollRate, roll_rate_actual, false));
  pidPitchRate.desired = pitch_rate_desired;
  pitchOutput_ = saturate_int16(pid_update(pidPitchRate, pitch_rate_actual, false));
  pidYawRate.desired = yaw_rate_desired;
  yawOutput_ = saturate_int16(pid_update(pidYawRate, yaw_rate_actual, false));
}

void AttitudePid::reset_roll_attitude(float roll_actual) { pid_reset(pidRoll, roll_actual); }
void AttitudePid::reset_pitch_attitude(float pitch_actual) { pid_reset(pidPitch, pitch_actual); }

void AttitudePid::reset_all(float roll_actual, float pitch_actual, float yaw_actual) {
  pid_reset(pidRoll, roll_actual);
  pid_reset(pidPitch, pitch_actual);
  pid_reset(pidYaw, yaw_actual);
  pid_reset(pidRollRate, 0);
  pid_reset(pidPitchRate, 0);
  pid_reset(pidYawRate, 0);
}

void AttitudePid::actuator_output(std::int16_t* roll, std::int16_t* pitch,
                                  std::int16_t* yaw) const {
  *roll = rollOutput_;
  *pitch = pitchOutput_;
  *yaw = yawOutput_;
}

void AttitudePid::register_params(Registry& r) {
  const char* g = "pid_attitude";
  r.param_float(g, "roll_kp", &pidRoll.kp, kParamPersistent);
  r.param_float(g, "roll_ki", &pidRoll.ki, kParamPersistent);
  r.param_float(g, "roll_kd", &pidRoll.kd, kParamPersistent);
  r.param_float(g, "roll_kff", &pidRoll.kff, kParamPersistent);
  r.param_float(g, "pitch_kp", &pidPitch.kp, kParamPersistent);
  r.param_float(g, "pitch_ki", &pidPitch.ki, kParamPersistent);
  r.param_float(g, "pitch_kd", &pidPitch.kd, kParamPersistent);
  r.param_float(g, "pitch_kff", &pidPitch.kff, kParamPersistent);
  r.param_float(g, "yaw_kp", &pidYaw.kp, kParamPersistent);
  r.param_float(g, "yaw_ki", &pidYaw.ki, kParamPersistent);
  r.param_float(g, "yaw_kd", &pidYaw.kd, kParamPersistent);
  r.param_float(g, "yaw_kff", &pidYaw.kff, kParamPersistent);
  r.param_float(g, "yawMaxDelta", &yawMaxDelta, kParamPersistent);
  r.add_param(g, "attFiltEn", VarType::Int8, &attFiltEnable, kParamPersistent);
  r.param_float(g, "attFiltCut", &attFiltCutoff, kParamPersistent);

  g = "pid_rate";
  r.param_float(g, "roll_kp", &pidRollRate.kp, kParamPersistent);
  r.param_float(g, "roll_ki", &pidRollRate.ki, kParamPersistent);
  r.param_float(g, "roll_kd", &pidRollRate.kd, kParamPersistent);
  r.param_float(g, "roll_kff", &pidRollRate.kff, kParamPersistent);
  r.param_float(g, "pitch_kp", &pidPitchRate.kp, kParamPersistent);
  r.param_float(g, "pitch_ki", &pidPitchRate.ki, kParamPersistent);
  r.param_float(g, "pitch_kd", &pidPitchRate.kd, kParamPersistent);
  r.param_float(g, "pitch_kff", &pidPitchRate.kff, kParamPersistent);
  r.param_float(g, "yaw_kp", &pidYawRate.kp, kParamPersistent);
  r.param_float(g, "yaw_ki", &pidYawRate.ki, kParamPersistent);
  r.param_float(g, "yaw_kd", &pidYawRate.kd, kParamPersistent);
  r.param_float(g, "yaw_kff", &pidYawRate.kff, kParamPersistent);
  r.add_param(g, "rateFiltEn", VarType::Int8, &rateFiltEnable, kParamPersistent);
  r.param_float(g, "omxFiltCut", &omxFiltCutoff, kParamPersistent);
  r.param_float(g, "omyFiltCut", &omyFiltCutoff, kParamPersistent);
  r.param_float(g, "omzFiltCut", &omzFiltCutoff, kParamPersistent);
  // The PID terms, as attitude_pid_controller.c logs them.
  struct Term {
    const char* axis;
    const PidObject* pid;
  };
  static const char* const kOut[] = {"outP", "outI", "outD", "outFF"};
  const Term att[] = {{"roll", &pidRoll}, {"pitch", &pidPitch}, {"yaw", &pidYaw}};
  const Term rate[] = {{"roll", &pidRollRate}, {"pitch", &pidPitchRate}, {"yaw", &pidYawRate}};
  for (const auto* set : {att, rate}) {
    const char* group = set == att ? "pid_attitude" : "pid_rate";
    for (int i = 0; i < 3; ++i) {
      const PidObject* p = set[i].pid;
      const float* out[] = {&p->outP, &p->outI, &p->outD, &p->outFF};
      for (int k = 0; k < 4; ++k) {
        const std::string name = std::string(set[i].axis) + "_" + kOut[k];
        r.log_float(group, name.c_str(), out[k]);
      }
    }
  }
}

}  // namespace crazysim::fw
