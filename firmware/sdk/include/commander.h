/* Setpoints from their sources, by priority (commander.h). */
#ifndef COMMANDER_H_
#define COMMANDER_H_

#include <stdbool.h>
#include <stdint.h>

#include "stabilizer_types.h"

CRAZYSIM_EXTERN_C_BEGIN

#define COMMANDER_PRIORITY_DISABLE 0
#define COMMANDER_PRIORITY_LOWEST 1
#define COMMANDER_PRIORITY_HIGHLEVEL 1
#define COMMANDER_PRIORITY_CRTP 2
#define COMMANDER_PRIORITY_EXTRX 3

bool commanderTest(void);
/* ms since the last setpoint from any source. */
uint32_t commanderGetInactivityTime(void);
/* A setpoint at `priority`; it wins over lower priorities until it goes stale. */
void commanderSetSetpoint(setpoint_t *setpoint, int priority);
int commanderGetActivePriority(void);
/* Lets lower priorities (the high-level commander) take over again. */
void commanderRelaxPriority(void);
void commanderGetSetpoint(setpoint_t *setpoint, const state_t *state);

CRAZYSIM_EXTERN_C_END

#endif /* COMMANDER_H_ */
