/* crazysim example app: reads and writes the drone's own params and logs from appMain, as
 * the firmware's app_internal_param_log does. Every 500 ms it reads the estimated height
 * and the active estimator; once airborne it raises the position controller's z gain. */
#include <stdbool.h>
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "log.h"
#include "param.h"
#include "task.h"

#define DEBUG_MODULE "PARAMLOG"
#include "debug.h"

static float lastHeight = 0;
static uint8_t lastEstimator = 0;
static uint8_t gainRaised = 0;

void appMain() {
  const logVarId_t idZ = logGetVarId("stateEstimate", "z");
  const paramVarId_t idEstimator = paramGetVarId("stabilizer", "estimator");
  const paramVarId_t idZKp = paramGetVarId("posCtlPid", "zKp");
  if (!logVarIdIsValid(idZ) || !PARAM_VARID_IS_VALID(idEstimator) || !PARAM_VARID_IS_VALID(idZKp)) {
    DEBUG_PRINT("a variable is missing\n");
    return;
  }
  while (1) {
    vTaskDelay(M2T(500));
    lastHeight = logGetFloat(idZ);
    lastEstimator = (uint8_t)paramGetUint(idEstimator);
    if (!gainRaised && lastHeight > 0.4f) {
      paramSetFloat(idZKp, paramGetFloat(idZKp) * 1.25f);
      gainRaised = 1;
      DEBUG_PRINT("airborne at %.2f m (estimator %d): posCtlPid.zKp now %.2f\n", (double)lastHeight,
                  lastEstimator, (double)paramGetFloat(idZKp));
    }
  }
}

LOG_GROUP_START(paramlog)
LOG_ADD(LOG_FLOAT, height, &lastHeight)
LOG_ADD(LOG_UINT8, estimator, &lastEstimator)
LOG_ADD(LOG_UINT8, gainRaised, &gainRaised)
LOG_GROUP_STOP(paramlog)
