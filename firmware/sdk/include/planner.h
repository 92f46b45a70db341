/* The high-level commander's planner states (planner.h, the part apps see). */
#ifndef CRAZYSIM_PLANNER_H_
#define CRAZYSIM_PLANNER_H_

enum trajectory_state {
  TRAJECTORY_STATE_IDLE = 0,     /* motors off */
  TRAJECTORY_STATE_FLYING = 1,   /* following a plan, then hovering at its end */
  TRAJECTORY_STATE_LANDING = 3,  /* following a plan, motors off at its end */
  TRAJECTORY_STATE_DISABLED = 4, /* no setpoints, motors allowed */
};

#endif /* CRAZYSIM_PLANNER_H_ */
