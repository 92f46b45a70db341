/* Event groups: nothing beyond the apps' event_groups.h yet. */
#ifndef CRAZYSIM_FW_EVENT_GROUPS_H
#define CRAZYSIM_FW_EVENT_GROUPS_H
#endif /* CRAZYSIM_FW_EVENT_GROUPS_H */
