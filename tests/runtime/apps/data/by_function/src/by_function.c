/* Test app: log variables computed by functions (LOG_ADD_BY_FUNCTION), as the firmware's
 * logByFunction_t: the tick they are read at, and twice a param through the data pointer. */
#include <stdint.h>

#include "log.h"
#include "param.h"

static float gain = 1.5f;

static uint32_t read_tick(uint32_t timestamp, void *data) {
  (void)data;
  return timestamp;
}

static float read_twice(uint32_t timestamp, void *data) {
  (void)timestamp;
  return 2.0f * *(const float *)data;
}

static logByFunction_t tickFn = {.acquireUInt32 = read_tick, .data = 0};
static logByFunction_t twiceFn = {.aquireFloat = read_twice, .data = &gain};

PARAM_GROUP_START(byfn)
PARAM_ADD(PARAM_FLOAT, gain, &gain)
PARAM_GROUP_STOP(byfn)

LOG_GROUP_START(byfn)
LOG_ADD_BY_FUNCTION(LOG_UINT32, tick, &tickFn)
LOG_ADD_BY_FUNCTION(LOG_FLOAT, twice, &twiceFn)
LOG_GROUP_STOP(byfn)
