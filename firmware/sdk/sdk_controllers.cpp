// controller.h and controller_{pid,mellinger,indi,brescianini,lee}.h: the drone's own controllers,
// callable from an out-of-tree controller. The setpoint is copied before a built-in
// controller sees it (crazysim's PID writes its position loop's velocities into it).
#include "controller.h"
#include "controller_brescianini.h"
#include "controller_indi.h"
#include "controller_lee.h"
#include "controller_mellinger.h"
#include "controller_pid.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"

using crazysim::fw::Controller;
using crazysim::fw::Stack;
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

}  // namespace

extern "C" {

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
