/* Parameters (param.h): PARAM_GROUP_START ... PARAM_GROUP_STOP declares a group whose
 * variables join the drone's param TOC when the app is loaded, so that cflib and the
 * scenario's `param` lines see them by "group.name". */
#ifndef CRAZYSIM_PARAM_H_
#define CRAZYSIM_PARAM_H_

#include <stdint.h>

#include "crazysim_sdk.h"
#include "param_logic.h"

struct param_s {
  uint8_t type;
  uint8_t extended_type;
  char *name;
  void *address;
  void (*callback)(void); /* called after a write */
  void *(*getter)(void);  /* the default value, for params whose default is computed */
};

typedef uint8_t *(*paramGetterUInt8)(void);
typedef uint16_t *(*paramGetterUInt16)(void);
typedef uint32_t *(*paramGetterUInt32)(void);
typedef uint64_t *(*paramGetterUInt64)(void);
typedef float *(*paramGetterFloat)(void);

/* The TOC type byte: size in bits 0-1, float in bit 2, unsigned in bit 3. */
#define PARAM_BYTES_MASK 0x03
#define PARAM_1BYTE 0x00
#define PARAM_2BYTES 0x01
#define PARAM_4BYTES 0x02
#define PARAM_8BYTES 0x03

#define PARAM_TYPE_MASK 0x0F
#define PARAM_TYPE_INT (0x00 << 2)
#define PARAM_TYPE_FLOAT (0x01 << 2)

#define PARAM_SIGNED (0x00 << 3)
#define PARAM_UNSIGNED (0x01 << 3)

#define PARAM_VARIABLE (0x00 << 7)
#define PARAM_GROUP (0x01 << 7)

#define PARAM_EXTENDED (1 << 4)
#define PARAM_CORE (1 << 5)
#define PARAM_RONLY (1 << 6)

#define PARAM_START 1
#define PARAM_STOP 0

#define PARAM_SYNC 0x02

/* Extended type bits (the second byte of TYPE). */
#define PARAM_PERSISTENT (1 << 8)

#define PARAM_PERSISTENT_NOT_STORED 0
#define PARAM_PERSISTENT_STORED 1
#define PARAM_NOT_FOUND 2

#define PARAM_UINT8 (PARAM_1BYTE | PARAM_TYPE_INT | PARAM_UNSIGNED)
#define PARAM_INT8 (PARAM_1BYTE | PARAM_TYPE_INT | PARAM_SIGNED)
#define PARAM_UINT16 (PARAM_2BYTES | PARAM_TYPE_INT | PARAM_UNSIGNED)
#define PARAM_INT16 (PARAM_2BYTES | PARAM_TYPE_INT | PARAM_SIGNED)
#define PARAM_UINT32 (PARAM_4BYTES | PARAM_TYPE_INT | PARAM_UNSIGNED)
#define PARAM_INT32 (PARAM_4BYTES | PARAM_TYPE_INT | PARAM_SIGNED)
#define PARAM_FLOAT (PARAM_4BYTES | PARAM_TYPE_FLOAT | PARAM_SIGNED)

#define PARAM_ADD_FULL(TYPE, NAME, ADDRESS, CALLBACK, DEFAULT_GETTER)             \
  {.type = ((TYPE) <= 0xFF) ? ((TYPE)&0xFF) : (((TYPE) | PARAM_EXTENDED) & 0xFF), \
   .extended_type = (((TYPE)&0xFF00) >> 8),                                       \
   .name = (char *)#NAME,                                                         \
   .address = (void *)(ADDRESS),                                                  \
   .callback = (void (*)(void))CALLBACK,                                          \
   .getter = (void *(*)(void))DEFAULT_GETTER},

#define PARAM_ADD(TYPE, NAME, ADDRESS) PARAM_ADD_FULL(TYPE, NAME, ADDRESS, 0, 0)
#define PARAM_ADD_WITH_CALLBACK(TYPE, NAME, ADDRESS, CALLBACK) \
  PARAM_ADD_FULL(TYPE, NAME, ADDRESS, CALLBACK, 0)
#define PARAM_ADD_CORE(TYPE, NAME, ADDRESS) PARAM_ADD(TYPE | PARAM_CORE, NAME, ADDRESS)
#define PARAM_ADD_CORE_WITH_CALLBACK(TYPE, NAME, ADDRESS, CALLBACK) \
  PARAM_ADD_WITH_CALLBACK(TYPE | PARAM_CORE, NAME, ADDRESS, CALLBACK)

#define PARAM_ADD_GROUP(TYPE, NAME, ADDRESS) \
  {.type = TYPE,                             \
   .extended_type = 0,                       \
   .name = (char *)#NAME,                    \
   .address = (void *)(ADDRESS),             \
   .callback = 0,                            \
   .getter = 0},

/* On the Crazyflie the linker gathers these tables from ".param.*" sections; in an app
 * built by crazysim they land in one section that the loader walks. */
#define PARAM_GROUP_START(NAME)                                        \
  static struct param_s __params_##NAME[]                              \
      __attribute__((section("crazysim_param"), used, aligned(8))) = { \
          PARAM_ADD_GROUP(PARAM_GROUP | PARAM_START, NAME, 0x0)

#define PARAM_GROUP_STOP(NAME)                                \
  PARAM_ADD_GROUP(PARAM_GROUP | PARAM_STOP, stop_##NAME, 0x0) \
  }                                                           \
  ;

#endif /* CRAZYSIM_PARAM_H_ */
