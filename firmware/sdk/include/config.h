/* Platform constants (config.h, the part apps use). */
#ifndef CRAZYSIM_CONFIG_H_
#define CRAZYSIM_CONFIG_H_

#include "crazysim_sdk.h"

#define CRAZYSIM 1
#define CRAZYFLIE_FW 1

#endif /* CRAZYSIM_CONFIG_H_ */
