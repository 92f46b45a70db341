/* Reading and writing params from firmware code (param_logic.h). */
#ifndef CRAZYSIM_PARAM_LOGIC_H_
#define CRAZYSIM_PARAM_LOGIC_H_

#include <stdbool.h>
#include <stdint.h>

#include "crazysim_sdk.h"

CRAZYSIM_EXTERN_C_BEGIN

typedef struct paramVarId_s {
  uint16_t id;    /* TOC id, 0xffff when not found */
  uint16_t index; /* position in the drone's table */
} __attribute__((packed)) paramVarId_t;

paramVarId_t paramGetVarId(const char *group, const char *name);
/* "group.name" */
paramVarId_t paramGetVarIdFromComplete(const char *completeName);

#define PARAM_VARID_IS_VALID(varId) ((varId).id != 0xffffu)

/* The TOC type byte (PARAM_UINT8, PARAM_FLOAT, ...). */
int paramGetType(paramVarId_t varid);
void paramGetGroupAndName(paramVarId_t varid, char **group, char **name);
uint8_t paramVarSize(int type);

float paramGetFloat(paramVarId_t varid);
int paramGetInt(paramVarId_t varid);
unsigned int paramGetUint(paramVarId_t varid);
void paramSetInt(paramVarId_t varid, int valuei);
void paramSetFloat(paramVarId_t varid, float valuef);
/* Stores the param's value in the drone's persistent storage (true on success). */
bool paramPersistentStoreByVarId(paramVarId_t varid);

CRAZYSIM_EXTERN_C_END

#endif /* CRAZYSIM_PARAM_LOGIC_H_ */
