/* System start (system.h, the part apps use). */
#ifndef __SYSTEM_H__
#define __SYSTEM_H__

#include <stdbool.h>
#include <stdint.h>

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

/* Returns once the system has started (at once: apps start after the system). */
void systemWaitStart(void);
bool systemTest(void);

CRAZYSIM_EXTERN_C_END

#endif /* __SYSTEM_H__ */
