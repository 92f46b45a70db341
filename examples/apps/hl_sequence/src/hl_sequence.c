/* crazysim example app: the drone flies a sequence on its own, from appMain through the
 * high-level commander: take off, a square at 0.8 m, land. No ground station needed. */
#include <stdbool.h>
#include <stdint.h>

#include "FreeRTOS.h"
#include "app.h"
#include "crtp_commander_high_level.h"
#include "log.h"
#include "task.h"

#define DEBUG_MODULE "SEQUENCE"
#include "debug.h"

static uint8_t leg = 0;

static void waitUntilFinished(void) {
  while (!crtpCommanderHighLevelIsTrajectoryFinished()) vTaskDelay(M2T(20));
}

void appMain() {
  vTaskDelay(M2T(1000));
  DEBUG_PRINT("take off\n");
  crtpCommanderHighLevelTakeoff(0.8f, 2.0f);
  waitUntilFinished();
  const float corners[4][2] = {{0.5f, 0}, {0.5f, 0.5f}, {0, 0.5f}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    leg = (uint8_t)(i + 1);
    crtpCommanderHighLevelGoTo(corners[i][0], corners[i][1], 0.8f, 0, 1.5f, false);
    waitUntilFinished();
  }
  DEBUG_PRINT("land\n");
  crtpCommanderHighLevelLand(0.0f, 2.0f);
  waitUntilFinished();
  crtpCommanderHighLevelStop();
  leg = 5;
}

LOG_GROUP_START(sequence)
LOG_ADD(LOG_UINT8, leg, &leg)
LOG_GROUP_STOP(sequence)
