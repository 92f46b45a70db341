/* CRTP packets as firmware code sees them (crtp.h, the part apps use). */
#ifndef CRAZYSIM_CRTP_H_
#define CRAZYSIM_CRTP_H_

#include <stdint.h>

#include "crazysim_sdk.h"

#define CRTP_MAX_DATA_SIZE 30

typedef enum {
  CRTP_PORT_CONSOLE = 0x00,
  CRTP_PORT_PARAM = 0x02,
  CRTP_PORT_SETPOINT = 0x03,
  CRTP_PORT_MEM = 0x04,
  CRTP_PORT_LOG = 0x05,
  CRTP_PORT_LOCALIZATION = 0x06,
  CRTP_PORT_SETPOINT_GENERIC = 0x07,
  CRTP_PORT_SETPOINT_HL = 0x08,
  CRTP_PORT_PLATFORM = 0x0D,
  CRTP_PORT_LINK = 0x0F,
} CRTPPort;

typedef struct _CRTPPacket {
  uint8_t size; /* bytes of data */
  union {
    struct {
      union {
        uint8_t header;
        struct {
          uint8_t channel : 2;
          uint8_t reserved : 2;
          uint8_t port : 4;
        };
      };
      uint8_t data[CRTP_MAX_DATA_SIZE];
    };
    uint8_t raw[CRTP_MAX_DATA_SIZE + 1];
  };
} __attribute__((packed)) CRTPPacket;

#endif /* CRAZYSIM_CRTP_H_ */
