/* The console (console.h): text to the CRTP console port, which cflib's `console` and
 * `crazysim run --console` show line by line. */
#ifndef CONSOLE_H_
#define CONSOLE_H_

#include <stdbool.h>

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

bool consoleTest(void);
int consolePutchar(int ch);
int consolePutcharFromISR(int ch);
int consolePuts(const char *str);
void consoleFlush(void);
/* printf to the console (the firmware's is a macro over its own eprintf). */
int consolePrintf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

CRAZYSIM_EXTERN_C_END

#endif /* CONSOLE_H_ */
