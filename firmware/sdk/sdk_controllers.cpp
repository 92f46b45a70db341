// controller.h and controller_{pid,mellinger,indi,brescianini,lee}.h: the drone's own controllers,
// callable from an out-of-tree controller, and Mellinger and Lee over a caller-owned struct
// (the real headers' controllerMellinger_t and controllerLee_t: the same controller run on a
// copy loaded from and stored back to the struct). The setpoint is copied before a built-in
// controller sees it (the controllers take it non-const; none writes it).
#include "controller.h"
#include "controller_brescianini.h"
#include "controller_indi.h"
#include "controller_lee.h"
#include "controller_mellinger.h"
#include "controller_pid.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"

using crazysim::fw::Controller;
using crazysim::fw::ControllerLee;
using crazysim::fw::ControllerMellinger;
using crazysim::fw::Mat33;
using crazysim::fw::Stack;
using crazysim::fw::Vec3;
using crazysim::fw::sdk::current;

namespace {

Stack* stack() {
  auto* c = current();
  return c ? c->stack : nullptr;
}

void run(Controller& c, control_t* control, const setpoint_t* setpoint, const sensorData_t* sensors,
         const state_t* state, stabilizerStep_t step) {
  if (control == nullptr || setpoint == nullptr || sensors == nullptr || state == nullptr) return;
  crazysim::fw::setpoint_t sp = *reinterpret_cast<const crazysim::fw::setpoint_t*>(setpoint);
  c.update(reinterpret_cast<crazysim::fw::control_t*>(control), &sp,
           reinterpret_cast<const crazysim::fw::sensorData_t*>(sensors),
           reinterpret_cast<const crazysim::fw::state_t*>(state), step);
}

Vec3 from_c(const struct vec& v) { return {v.x, v.y, v.z}; }
struct vec to_c(const Vec3& v) {
  return mkvec(v.x, v.y, v.z);
}
Mat33 from_c(const struct mat33& m) {
  Mat33 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
  }
  return r;
}
struct mat33 to_c(const Mat33& m) {
  struct mat33 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
  }
  return r;
}

// The struct and the controller's fields, one for one (the controller keeps the logged
// desired z axis as zdx/zdy/zdz and the position integrals as i_err_*).
template <typename S, typename C>
void mellinger_fields(S& s, C& c, bool to_struct) {
  auto f = [to_struct](float& a, float& b) { to_struct ? (a = b) : (b = a); };
  f(s.mass, c.mass), f(s.massThrust, c.massThrust);
  f(s.kp_xy, c.kp_xy), f(s.kd_xy, c.kd_xy), f(s.ki_xy, c.ki_xy), f(s.i_range_xy, c.i_range_xy);
  f(s.kp_z, c.kp_z), f(s.kd_z, c.kd_z), f(s.ki_z, c.ki_z), f(s.i_range_z, c.i_range_z);
  f(s.kR_xy, c.kR_xy), f(s.kw_xy, c.kw_xy), f(s.ki_m_xy, c.ki_m_xy);
  f(s.i_range_m_xy, c.i_range_m_xy);
  f(s.kR_z, c.kR_z), f(s.kw_z, c.kw_z), f(s.ki_m_z, c.ki_m_z), f(s.i_range_m_z, c.i_range_m_z);
  f(s.kd_omega_rp, c.kd_omega_rp);
  f(s.i_error_x, c.i_err_x), f(s.i_error_y, c.i_err_y), f(s.i_error_z, c.i_err_z);
  f(s.prev_omega_roll, c.prev_omega_roll), f(s.prev_omega_pitch, c.prev_omega_pitch);
  f(s.prev_setpoint_omega_roll, c.prev_setpoint_omega_roll);
  f(s.prev_setpoint_omega_pitch, c.prev_setpoint_omega_pitch);
  f(s.i_error_m_x, c.i_error_m_x), f(s.i_error_m_y, c.i_error_m_y);
  f(s.i_error_m_z, c.i_error_m_z);
  f(s.z_axis_desired.x, c.zdx), f(s.z_axis_desired.y, c.zdy), f(s.z_axis_desired.z, c.zdz);
  f(s.cmd_thrust, c.cmd_thrust), f(s.cmd_roll, c.cmd_roll), f(s.cmd_pitch, c.cmd_pitch);
  f(s.cmd_yaw, c.cmd_yaw), f(s.r_roll, c.r_roll), f(s.r_pitch, c.r_pitch);
  f(s.r_yaw, c.r_yaw), f(s.accelz, c.accelz);
}

void lee_to_struct(const ControllerLee& c, controllerLee_t* s) {
  s->mass = c.mass;
  s->thrustSi = c.thrustSi;
  s->J = to_c(c.J);
  s->Kpos_P = to_c(c.Kpos_P);
  s->Kpos_P_limit = c.Kpos_P_limit;
  s->Kpos_D = to_c(c.Kpos_D);
  s->Kpos_D_limit = c.Kpos_D_limit;
  s->Kpos_I = to_c(c.Kpos_I);
  s->Kpos_I_limit = c.Kpos_I_limit;
  s->i_error_pos = to_c(c.i_error_pos);
  s->p_error = to_c(c.p_error);
  s->v_error = to_c(c.v_error);
  s->KR = to_c(c.KR);
  s->Komega = to_c(c.Komega);
  s->KI = to_c(c.KI);
  s->i_error_att = to_c(c.i_error_att);
  s->rpy = to_c(c.rpy);
  s->rpy_des = to_c(c.rpy_des);
  s->R_des = to_c(c.R_des);
  s->omega = to_c(c.omega);
  s->omega_r = to_c(c.omega_r);
  s->u = to_c(c.u);
}

void lee_from_struct(const controllerLee_t& s, ControllerLee* c) {
  c->mass = s.mass;
  c->thrustSi = s.thrustSi;
  c->J = from_c(s.J);
  c->Kpos_P = from_c(s.Kpos_P);
  c->Kpos_P_limit = s.Kpos_P_limit;
  c->Kpos_D = from_c(s.Kpos_D);
  c->Kpos_D_limit = s.Kpos_D_limit;
  c->Kpos_I = from_c(s.Kpos_I);
  c->Kpos_I_limit = s.Kpos_I_limit;
  c->i_error_pos = from_c(s.i_error_pos);
  c->p_error = from_c(s.p_error);
  c->v_error = from_c(s.v_error);
  c->KR = from_c(s.KR);
  c->Komega = from_c(s.Komega);
  c->KI = from_c(s.KI);
  c->i_error_att = from_c(s.i_error_att);
  c->rpy = from_c(s.rpy);
  c->rpy_des = from_c(s.rpy_des);
  c->R_des = from_c(s.R_des);
  c->omega = from_c(s.omega);
  c->omega_r = from_c(s.omega_r);
  c->u = from_c(s.u);
}

// The drone's Lee for its platform numbers (CF_MASS, the maximum thrust), or the 2.1's.
ControllerLee lee_like_the_drone() {
  if (Stack* s = stack()) return s->controller_lee;
  return ControllerLee(0.029f, 4 * 0.12f);
}

}  // namespace

extern "C" {

void controllerMellingerInit(controllerMellinger_t* self) {
  if (self == nullptr) return;
  ControllerMellinger c = stack() ? stack()->controller_mellinger : ControllerMellinger();
  mellinger_fields(*self, c, true);
  self->i_error_x = self->i_error_y = self->i_error_z = 0;
  self->i_error_m_x = self->i_error_m_y = self->i_error_m_z = 0;
}

bool controllerMellingerTest(controllerMellinger_t*) { return true; }

void controllerMellinger(controllerMellinger_t* self, control_t* control,
                         const setpoint_t* setpoint, const sensorData_t* sensors,
                         const state_t* state, const stabilizerStep_t step) {
  if (self == nullptr) return;
  ControllerMellinger c;
  mellinger_fields(*self, c, false);
  run(c, control, setpoint, sensors, state, step);
  mellinger_fields(*self, c, true);
}

void controllerLeeInit(controllerLee_t* self) {
  if (self == nullptr) return;
  lee_to_struct(lee_like_the_drone(), self);
  controllerLeeReset(self);
}

void controllerLeeReset(controllerLee_t* self) {
  if (self == nullptr) return;
  self->i_error_pos = vzero();
  self->i_error_att = vzero();
}

void controllerLee(controllerLee_t* self, control_t* control, const setpoint_t* setpoint,
                   const sensorData_t* sensors, const state_t* state, const uint32_t tick) {
  if (self == nullptr) return;
  ControllerLee c = lee_like_the_drone();
  lee_from_struct(*self, &c);
  run(c, control, setpoint, sensors, state, tick);
  lee_to_struct(c, self);
}

void controllerPidInit(void) {
  if (Stack* s = stack()) s->controller_pid.init();
}

bool controllerPidTest(void) { return stack() ? stack()->controller_pid.test() : false; }

void controllerPid(control_t* control, const setpoint_t* setpoint, const sensorData_t* sensors,
                   const state_t* state, const stabilizerStep_t step) {
  if (Stack* s = stack()) run(s->controller_pid, control, setpoint, sensors, state, step);
}

void controllerMellingerFirmwareInit(void) {
  if (Stack* s = stack()) s->controller_mellinger.init();
}

bool controllerMellingerFirmwareTest(void) {
  return stack() ? stack()->controller_mellinger.test() : false;
}

void controllerMellingerFirmware(control_t* control, const setpoint_t* setpoint,
                                 const sensorData_t* sensors, const state_t* state,
                                 const stabilizerStep_t step) {
  if (Stack* s = stack()) run(s->controller_mellinger, control, setpoint, sensors, state, step);
}

void controllerINDIInit(void) {
  if (Stack* s = stack()) s->controller_indi.init();
}

bool controllerINDITest(void) { return stack() ? stack()->controller_indi.test() : false; }

void controllerINDI(control_t* control, const setpoint_t* setpoint, const sensorData_t* sensors,
                    const state_t* state, const stabilizerStep_t step) {
  if (Stack* s = stack()) run(s->controller_indi, control, setpoint, sensors, state, step);
}

void controllerINDIEnterPreciseLand(void) {}
void controllerINDIExitPreciseLand(void) {}

void controllerBrescianiniInit(void) {
  if (Stack* s = stack()) s->controller_brescianini.init();
}

bool controllerBrescianiniTest(void) {
  return stack() ? stack()->controller_brescianini.test() : false;
}

void controllerBrescianini(control_t* control, const setpoint_t* setpoint,
                           const sensorData_t* sensors, const state_t* state,
                           const stabilizerStep_t step) {
  if (Stack* s = stack()) run(s->controller_brescianini, control, setpoint, sensors, state, step);
}

void controllerLeeFirmwareInit(void) {
  if (Stack* s = stack()) s->controller_lee.init();
}

bool controllerLeeFirmwareTest(void) { return stack() ? stack()->controller_lee.test() : false; }

void controllerLeeFirmware(control_t* control, const setpoint_t* setpoint,
                           const sensorData_t* sensors, const state_t* state, const uint32_t tick) {
  if (Stack* s = stack()) run(s->controller_lee, control, setpoint, sensors, state, tick);
}

void controllerInit(ControllerType type) {
  if (Stack* s = stack()) s->controller_param = static_cast<std::uint8_t>(type);
}

bool controllerTest(void) { return true; }

void controller(control_t* control, const setpoint_t* setpoint, const sensorData_t* sensors,
                const state_t* state, const stabilizerStep_t step) {
  Stack* s = stack();
  if (s == nullptr) return;
  // The active controller, unless it is the app's own (that would recurse).
  Controller& c = const_cast<Controller&>(s->controller());
  if (&c == &s->controller_oot) return;
  run(c, control, setpoint, sensors, state, step);
}

ControllerType controllerGetType(void) {
  Stack* s = stack();
  return static_cast<ControllerType>(s ? s->active_controller_type() : 0);
}

const char* controllerGetName(void) {
  Stack* s = stack();
  return s ? s->controller().name() : "";
}

}  // extern "C"
