// commander.h: setpoints from an app enter the drone's commander like any other source.
#include "commander.h"
#include "firmware/commander.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"

using crazysim::fw::Stack;
using crazysim::fw::sdk::current;

namespace {

Stack* stack() {
  auto* c = current();
  return c ? c->stack : nullptr;
}

}  // namespace

extern "C" {

bool commanderTest(void) { return true; }

uint32_t commanderGetInactivityTime(void) {
  Stack* s = stack();
  return s ? s->commander.inactivity_ms(s->tick_count()) : 0;
}

void commanderSetSetpoint(setpoint_t* setpoint, int priority) {
  Stack* s = stack();
  if (s == nullptr || setpoint == nullptr) return;
  s->set_setpoint(*reinterpret_cast<const crazysim::fw::setpoint_t*>(setpoint), priority);
}

int commanderGetActivePriority(void) {
  Stack* s = stack();
  return s ? s->commander.active_priority() : 0;
}

void commanderRelaxPriority(void) {
  if (Stack* s = stack()) s->commander.relax_priority();
}

void commanderGetSetpoint(setpoint_t* setpoint, const state_t* state) {
  Stack* s = stack();
  if (s == nullptr || setpoint == nullptr || state == nullptr) return;
  s->commander.get_setpoint(reinterpret_cast<crazysim::fw::setpoint_t*>(setpoint),
                            *reinterpret_cast<const crazysim::fw::state_t*>(state));
}

}  // extern "C"
