/* The microsecond clock (usec_time.h): simulated time since boot. */
#pragma once

#include <stdint.h>

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

uint64_t usecTimestamp(void);

CRAZYSIM_EXTERN_C_END
