/* Test app: calls a firmware function crazysim's SDK does not have. */
#include "app.h"

void ledseqRun(void* seq);

void appMain() { ledseqRun(0); }
