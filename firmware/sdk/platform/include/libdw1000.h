/* Stands in for the DW1000 radio library's header (the checkout's libdw1000 submodule,
 * absent and not needed): only the names that portable code reaches through the Loco
 * deck's header (locodeck.h, included by crtp_localization_service.c). The UWB radio is
 * not simulated: its deck driver is not built. */
#ifndef CRAZYSIM_LIBDW1000_H
#define CRAZYSIM_LIBDW1000_H

#include <stdint.h>

typedef struct dwDevice_s dwDevice_t;
typedef union dwTime_u {
  uint8_t raw[5];
  uint64_t full;
  struct {
    uint32_t low32;
    uint8_t high8;
  } __attribute__((packed));
} dwTime_t;

#endif /* CRAZYSIM_LIBDW1000_H */
