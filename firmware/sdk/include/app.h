/* The app layer (app.h): the app defines appMain, run as a task of its drone after the
 * system has started; appInit is the firmware's and not called by apps. */
#pragma once

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

void appInit(void);
void appMain(void);

CRAZYSIM_EXTERN_C_END
