/* The nRF51 side of syslink (the Crazyflie's radio and power chip, on UART6): the real
 * syslink.c, radiolink.c, pm_stm32f4.c and ow_syslink.c run above it unchanged. What the
 * STM32's UART driver (uart_syslink.c) gives them is restated here: the syslink packets the
 * nRF51 sends arrive in syslinkPacketDelivery, which syslink's task reads
 * (uartslkGetPacketBlocking); the frames the STM32 sends (uartslkSendDataDmaBlocking) are
 * parsed (start bytes, type, length, checksum) and answered as the nRF51 firmware does:
 * - radio: a CRTP packet from the air arrives as SYSLINK_RADIO_RAW (or _BROADCAST), at
 *   most two per tick (the UART's 1 Mbaud carries about two 32-byte frames per ms), and
 *   radiolink's answer to it (SYSLINK_RADIO_RAW) is the acknowledgement's payload: the
 *   downlink packet the host takes; SYSLINK_RADIO_RSSI every 100 ms while a client is
 *   connected; channel, data rate, address and power settings are accepted;
 * - power: SYSLINK_PM_BATTERY_STATE every 10 ms (flags 0: not charging, no USB; the
 *   host's battery voltage), once the STM32 asked for it (SYSLINK_PM_BATTERY_AUTOUPDATE);
 * - one-wire deck memories: the scan, info and read commands answered from the fitted
 *   decks' memories (fw_decks.c); writes refused;
 * - SYSLINK_SYS_NRF_VERSION: "crazysim".
 * Until uartslkEnableIncoming() the nRF51's packets are dropped, as the driver does. */
#include <stdbool.h>
#include <string.h>

#include "FreeRTOS.h"
#include "fw_devices.h"
#include "queue.h"
#include "syslink.h"
#include "task.h"
#include "uart_syslink.h"

#define AIR_QUEUE 32     /* packets from the air waiting for the UART */
#define AIR_PER_TICK 2   /* frames the UART carries per tick */
#define DOWN_QUEUE 64    /* downlink packets waiting for the host */
#define DELIVERY_QUEUE 8 /* syslinkPacketDelivery's length */
#define CRTP_MAX 32
/* An answer of the one-wire group that is none of its commands: ow_syslink.c takes it as a
 * failed transfer at once (the nRF51 firmware's answer to what it cannot do). */
#define OW_UNKNOWN (SYSLINK_OW_GROUP | 0x0f)

typedef struct {
  uint8_t size;
  uint8_t broadcast;
  uint8_t bytes[CRTP_MAX];
} air_packet;

static QueueHandle_t delivery;
static bool incoming;
static air_packet air[AIR_QUEUE];
static int air_head, air_count;
static air_packet down[DOWN_QUEUE];
static int down_head, down_count;
static bool battery_updates;
static float vbat_v = 4.2f;
static uint8_t rssi = 40;
static uint32_t ticks;

/* To the STM32, as the nRF51's UART interrupt would queue it. */
static void to_stm32(uint8_t type, const void *payload, uint8_t length) {
  if (!incoming || delivery == NULL) return;
  SyslinkPacket p;
  memset(&p, 0, sizeof p);
  p.type = type;
  p.length = length;
  if (length > 0) memcpy(p.data, payload, length);
  xQueueSendFromISR(delivery, &p, NULL);
}

void uartslkInit(void) {
  if (delivery == NULL) delivery = xQueueCreate(DELIVERY_QUEUE, sizeof(SyslinkPacket));
}

void uartslkEnableIncoming(void) { incoming = true; }

void uartslkGetPacketBlocking(SyslinkPacket *slp) { xQueueReceive(delivery, slp, portMAX_DELAY); }

void uartSyslinkDumpDebugProbe(void) {}

static void from_stm32(uint8_t type, const uint8_t *payload, uint8_t length) {
  switch (type) {
    case SYSLINK_RADIO_RAW:
      if (length >= 1 && down_count < DOWN_QUEUE) {
        air_packet *d = &down[(down_head + down_count++) % DOWN_QUEUE];
        d->size = length > CRTP_MAX ? CRTP_MAX : length;
        d->broadcast = 0;
        memcpy(d->bytes, payload, d->size);
      }
      break;
    case SYSLINK_PM_BATTERY_AUTOUPDATE:
      battery_updates = true;
      break;
    case SYSLINK_OW_SCAN: {
      const uint8_t found = (uint8_t)crazysim_fw_decks_count();
      to_stm32(SYSLINK_OW_SCAN, &found, 1);
      break;
    }
    case SYSLINK_OW_GETINFO: {
      /* {memory, its 8-byte ROM id}; memory 0xff: none there */
      uint8_t reply[9] = {0xff};
      if (length >= 1 && crazysim_fw_decks_serial(payload[0], reply + 1)) reply[0] = payload[0];
      to_stm32(SYSLINK_OW_GETINFO, reply, sizeof reply);
      break;
    }
    case SYSLINK_OW_READ: {
      /* {memory, address (2 bytes, little-endian), room for the bytes}: the request's length
       * says how many (at most 29); the reply is the request with the bytes filled in. A
       * read the memory cannot answer gets an unknown answer (the driver's read fails). */
      uint8_t reply[3 + 29];
      const int count = length - 3;
      if (length < 3 || count > 29) {
        to_stm32(OW_UNKNOWN, NULL, 0);
        break;
      }
      memcpy(reply, payload, 3);
      const int address = payload[1] | (payload[2] << 8);
      if (crazysim_fw_decks_read(payload[0], address, count, reply + 3))
        to_stm32(SYSLINK_OW_READ, reply, (uint8_t)length);
      else
        to_stm32(OW_UNKNOWN, NULL, 0);
      break;
    }
    case SYSLINK_OW_WRITE: {
      /* The decks' memories are read-only here (a write would reprogram the deck). */
      to_stm32(OW_UNKNOWN, NULL, 0);
      break;
    }
    case SYSLINK_SYS_NRF_VERSION: {
      static const char version[] = "crazysim";
      to_stm32(SYSLINK_SYS_NRF_VERSION, version, sizeof version);
      break;
    }
    default: /* radio settings, LEDs, power switches, the debug probe: accepted */
      break;
  }
}

/* A frame as syslinkSendPacket writes it: 0xBC 0xCF, type, length, payload, and the two
 * Fletcher-8 checksum bytes over type, length and payload. A malformed one is dropped. */
void uartslkSendDataDmaBlocking(uint32_t size, uint8_t *data) {
  if (size < 6 || data[0] != SYSLINK_START_BYTE1 || data[1] != SYSLINK_START_BYTE2) return;
  const uint8_t type = data[2], length = data[3];
  if ((uint32_t)length + 6 != size || length > SYSLINK_MTU) return;
  uint8_t a = 0, b = 0;
  for (uint32_t i = 2; i < 4u + length; ++i) {
    a = (uint8_t)(a + data[i]);
    b = (uint8_t)(b + a);
  }
  if (a != data[4 + length] || b != data[5 + length]) return;
  from_stm32(type, data + 4, length);
}

int crazysim_fw_radio_send(const uint8_t *packet, int size, int broadcast) {
  if (size < 1 || size > CRTP_MAX || air_count == AIR_QUEUE) return 0;
  air_packet *p = &air[(air_head + air_count++) % AIR_QUEUE];
  p->size = (uint8_t)size;
  p->broadcast = broadcast != 0;
  memcpy(p->bytes, packet, (size_t)size);
  return 1;
}

int crazysim_fw_radio_take(uint8_t *packet) {
  if (down_count == 0) return -1;
  const air_packet *d = &down[down_head];
  down_head = (down_head + 1) % DOWN_QUEUE;
  --down_count;
  memcpy(packet, d->bytes, d->size);
  return d->size;
}

void crazysim_fw_nrf_tick(const crazysim_fw_input *in) {
  ++ticks;
  vbat_v = in->vbat_v;
  rssi = in->rssi;
  int sent = 0;
  while (air_count > 0 && sent < AIR_PER_TICK) {
    const air_packet *p = &air[air_head];
    air_head = (air_head + 1) % AIR_QUEUE;
    --air_count;
    to_stm32(p->broadcast ? SYSLINK_RADIO_RAW_BROADCAST : SYSLINK_RADIO_RAW, p->bytes, p->size);
    ++sent;
  }
  if (sent == 0 && in->radio_poll) {
    const uint8_t null_packet = 0xff;
    to_stm32(SYSLINK_RADIO_RAW, &null_packet, 1);
  }
  if (in->radio_poll && ticks % 100 == 0) to_stm32(SYSLINK_RADIO_RSSI, &rssi, 1);
  if (battery_updates && ticks % 10 == 0) {
    uint8_t state[9];
    state[0] = 0; /* flags: not charging, no USB, cannot charge */
    memcpy(state + 1, &vbat_v, 4);
    const float charge_current = 0;
    memcpy(state + 5, &charge_current, 4);
    to_stm32(SYSLINK_PM_BATTERY_STATE, state, sizeof state);
  }
}
