/* DEBUG_PRINT (debug.h): console text prefixed with DEBUG_MODULE when the file defines it. */
#pragma once

#include "config.h"
#include "console.h"

#ifdef DEBUG_MODULE
#define DEBUG_FMT(fmt) DEBUG_MODULE ": " fmt
#endif
#ifndef DEBUG_FMT
#define DEBUG_FMT(fmt) fmt
#endif

#define DEBUG_PRINT(fmt, ...) consolePrintf(DEBUG_FMT(fmt), ##__VA_ARGS__)
#define DEBUG_PRINT_OS(fmt, ...)

#define TEST_AND_PRINT(e, msgOK, msgFail)
#define FAIL_PRINT(msg)
