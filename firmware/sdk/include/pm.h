/* Power management (pm.h, the part apps use): the simulated battery. */
#ifndef PM_H_
#define PM_H_

#include <stdbool.h>

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef enum {
  battery,
  charging,
  charged,
  lowPower,
  shutDown,
} PMStates;

typedef enum {
  charge100mA,
  charge500mA,
  chargeMax,
} PMChargeStates;

typedef enum {
  USBNone,
  USB500mA,
  USBWallAdapter,
} PMUSBPower;

/* Battery voltage, V (pm.vbat), and its extremes since boot. */
float pmGetBatteryVoltage(void);
float pmGetBatteryVoltageMin(void);
float pmGetBatteryVoltageMax(void);
/* pm.state is lowPower (below pm.lowVoltage for 5 s). */
bool pmIsBatteryLow(void);
bool pmIsChargerConnected(void);
bool pmIsCharging(void);
bool pmIsDischarging(void);

CRAZYSIM_EXTERN_C_END

#endif /* PM_H_ */
