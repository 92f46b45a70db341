/* Log variables (log.h): LOG_GROUP_START ... LOG_GROUP_STOP declares a group whose
 * variables join the drone's log TOC when the app is loaded; logGetVarId and the getters
 * read any variable of the drone by group and name. */
#ifndef __LOG_H__
#define __LOG_H__

#include <stdbool.h>
#include <stdint.h>

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef uint16_t logVarId_t;

logVarId_t logGetVarId(const char *group, const char *name);
static inline bool logVarIdIsValid(logVarId_t varId) { return varId != 0xffffu; }

/* LOG_UINT8 ... LOG_FLOAT */
int logGetType(logVarId_t varid);
void logGetGroupAndName(logVarId_t varid, char **group, char **name);
void *logGetAddress(logVarId_t varid);
uint8_t logVarSize(int type);
float logGetFloat(logVarId_t varid);
int logGetInt(logVarId_t varid);
unsigned int logGetUint(logVarId_t varid);

CRAZYSIM_EXTERN_C_END

struct log_s {
  uint8_t type;
  char *name;
  void *address;
};

#define LOG_UINT8 1
#define LOG_UINT16 2
#define LOG_UINT32 3
#define LOG_INT8 4
#define LOG_INT16 5
#define LOG_INT32 6
#define LOG_FLOAT 7
#define LOG_FP16 8

typedef uint8_t (*logAcquireUInt8)(uint32_t timestamp, void *data);
typedef uint16_t (*logAcquireUInt16)(uint32_t timestamp, void *data);
typedef uint32_t (*logAcquireUInt32)(uint32_t timestamp, void *data);
typedef int8_t (*logAcquireInt8)(uint32_t timestamp, void *data);
typedef int16_t (*logAcquireInt16)(uint32_t timestamp, void *data);
typedef int32_t (*logAcquireInt32)(uint32_t timestamp, void *data);
typedef float (*logAcquireFloat)(uint32_t timestamp, void *data);

typedef struct {
  union {
    logAcquireUInt8 acquireUInt8;
    logAcquireUInt16 acquireUInt16;
    logAcquireUInt32 acquireUInt32;
    logAcquireInt8 acquireInt8;
    logAcquireInt16 acquireInt16;
    logAcquireInt32 acquireInt32;
    logAcquireFloat aquireFloat;
  };
  void *data;
} logByFunction_t;

#define LOG_CORE 0x20
#define LOG_GROUP 0x80
#define LOG_BY_FUNCTION 0x40

#define LOG_START 1
#define LOG_STOP 0

#define LOG_ADD(TYPE, NAME, ADDRESS) \
  {.type = TYPE, .name = (char *)#NAME, .address = (void *)(ADDRESS)},
#define LOG_ADD_CORE(TYPE, NAME, ADDRESS) LOG_ADD(TYPE | LOG_CORE, NAME, ADDRESS)
#define LOG_ADD_BY_FUNCTION(TYPE, NAME, ADDRESS) \
  {.type = TYPE | LOG_BY_FUNCTION, .name = (char *)#NAME, .address = (void *)(ADDRESS)},
#define LOG_ADD_GROUP(TYPE, NAME, ADDRESS) \
  {.type = TYPE, .name = (char *)#NAME, .address = (void *)(ADDRESS)},
#define LOG_ADD_DEBUG(TYPE, NAME, ADDRESS) LOG_ADD(TYPE, NAME, ADDRESS)

/* Gathered from one section of the app's shared object by the loader (the Crazyflie's
 * linker script gathers ".log.*"). */
#define LOG_GROUP_START(NAME)                                        \
  static const struct log_s __logs_##NAME[]                          \
      __attribute__((section("crazysim_log"), used, aligned(8))) = { \
          LOG_ADD_GROUP(LOG_GROUP | LOG_START, NAME, 0x0)

#define LOG_GROUP_STOP(NAME)                            \
  LOG_ADD_GROUP(LOG_GROUP | LOG_STOP, stop_##NAME, 0x0) \
  }                                                     \
  ;

#endif /* __LOG_H__ */
