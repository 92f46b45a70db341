/* The decks beneath the checkout's own deck drivers (written for crazysim from the drivers'
 * interfaces; no code of the chips' vendors):
 * - the one-wire memory of each fitted deck, as Bitcraze programs it (header 0xEB, used
 *   pins, VID, PID, the header's CRC byte, then a TLV area with the board's name and
 *   revision and its own CRC byte; CRC-32 as IEEE 802.3, low byte kept). The simulated
 *   nRF51 (fw_nrf51.c) answers the firmware's one-wire scan, info and read commands from
 *   them, so the real deck_backend_onewire.c and deck_info.c find and decode the decks and
 *   pick their drivers by VID/PID;
 * - the Flow deck v2's PMW3901 optical-flow chip at its driver's interface (pmw3901.h:
 *   pmw3901Init, pmw3901ReadMotion), so the real flowdeck_v1v2.c runs above it: the
 *   chip accumulates the host's flow samples into whole motion counts (the remainder is
 *   kept for the next read, as the chip's integration does) and a motion-burst read
 *   returns and clears them, with the motion bit set when a sample arrived since the last
 *   read (0xB0 is what the driver accepts) and fixed surface-quality and shutter values
 *   (not modelled: what a well-lit, textured floor gives);
 * - the Flow deck v2's VL53L1x time-of-flight chip at the ST API's ranging calls that
 *   zranger2.c makes (start, stop, data ready, ranging data, distance mode, timing budget),
 *   so the real zranger2.c runs above it: a measurement is ready once the host's next range
 *   sample arrived after a start; nothing in range reads 8190 mm with the signal-fail status
 *   ( zranger2.c drops ranges of 5 m and more as outliers).
 * Every other part of the ST VL53L1 API is left out: the module links with --no-undefined,
 * so a deck driver that needs more of it is a link error naming the function. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "fw_devices.h"
#include "pmw3901.h"
#include "vl53l1x.h"

/* --- the deck connector's pins ------------------------------------------------------- */

/* deck_constants.h's pins by their number on the connector (the real deck_constants.c
 * also maps each to its STM32 port, which nothing above the deck API reads). */
const deckPin_t DECK_GPIO_RX1 = {.id = 0};
const deckPin_t DECK_GPIO_TX1 = {.id = 1};
const deckPin_t DECK_GPIO_SDA = {.id = 2};
const deckPin_t DECK_GPIO_SCL = {.id = 3};
const deckPin_t DECK_GPIO_IO1 = {.id = 4};
const deckPin_t DECK_GPIO_IO2 = {.id = 5};
const deckPin_t DECK_GPIO_IO3 = {.id = 6};
const deckPin_t DECK_GPIO_IO4 = {.id = 7};
const deckPin_t DECK_GPIO_TX2 = {.id = 8};
const deckPin_t DECK_GPIO_RX2 = {.id = 9};
const deckPin_t DECK_GPIO_SCK = {.id = 10};
const deckPin_t DECK_GPIO_MISO = {.id = 11};
const deckPin_t DECK_GPIO_MOSI = {.id = 12};

/* --- one-wire memories -------------------------------------------------------------- */

#define OW_BYTES 112 /* OW_MAX_SIZE */
#define MAX_DECKS 4

typedef struct {
  uint8_t memory[OW_BYTES];
  uint8_t serial[8];
} fitted_deck;

static fitted_deck decks[MAX_DECKS];
static int deck_count;

static uint32_t crc32_ieee(const uint8_t *p, int n) {
  uint32_t c = 0xffffffffu;
  for (int i = 0; i < n; ++i) {
    c ^= p[i];
    for (int b = 0; b < 8; ++b) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

static void fit_deck(uint8_t vid, uint8_t pid, const char *name, const char *revision) {
  if (deck_count == MAX_DECKS) return;
  fitted_deck *d = &decks[deck_count];
  memset(d->memory, 0xff, sizeof d->memory); /* an EEPROM's erased bytes */
  uint8_t *m = d->memory;
  m[0] = 0xeb;         /* header */
  memset(m + 1, 0, 4); /* used pins: informative only (printed by deck_info.c) */
  m[5] = vid;
  m[6] = pid;
  m[7] = (uint8_t)crc32_ieee(m, 7);
  m[8] = 0; /* TLV version */
  int n = 0;
  uint8_t *tlv = m + 10;
  const char *fields[2] = {name, revision};
  for (int k = 0; k < 2; ++k) {
    const int len = (int)strlen(fields[k]);
    tlv[n++] = (uint8_t)(k + 1); /* 1: board name, 2: board revision */
    tlv[n++] = (uint8_t)len;
    memcpy(tlv + n, fields[k], (size_t)len);
    n += len;
  }
  m[9] = (uint8_t)n;
  m[10 + n] = (uint8_t)crc32_ieee(m + 8, n + 2);
  /* The memory chip's 64-bit ROM id: family 0x2D (a 1-kbit EEPROM), a serial, a CRC byte
   * (not checked by the firmware). */
  d->serial[0] = 0x2d;
  for (int i = 1; i < 7; ++i) d->serial[i] = (uint8_t)(0x10 * deck_count + i);
  d->serial[7] = 0;
  ++deck_count;
}

void crazysim_fw_decks_configure(uint32_t fitted) {
  deck_count = 0;
  if (fitted & CRAZYSIM_FW_DECK_FLOW2) fit_deck(0xbc, 0x0f, "bcFlow2", "C");
}

int crazysim_fw_decks_count(void) { return deck_count; }

int crazysim_fw_decks_serial(int deck, uint8_t serial[8]) {
  if (deck < 0 || deck >= deck_count) return 0;
  memcpy(serial, decks[deck].serial, 8);
  return 1;
}

int crazysim_fw_decks_read(int deck, int address, int length, uint8_t *out) {
  if (deck < 0 || deck >= deck_count || address < 0 || length < 0 || address + length > OW_BYTES)
    return 0;
  memcpy(out, decks[deck].memory + address, (size_t)length);
  return 1;
}

/* --- the PMW3901 ------------------------------------------------------------------- */

static bool flow_fitted(void) {
  for (int i = 0; i < deck_count; ++i)
    if (decks[i].memory[5] == 0xbc && decks[i].memory[6] == 0x0f) return true;
  return false;
}

static float flow_counts[2]; /* the chip's axes: deltaX, deltaY, not yet read */
static bool flow_motion;

bool pmw3901Init(const deckPin_t csPin) {
  (void)csPin;
  flow_counts[0] = flow_counts[1] = 0;
  flow_motion = false;
  return flow_fitted(); /* the product id reads 0x49 only with the chip there */
}

void pmw3901ReadMotion(const deckPin_t csPin, motionBurst_t *motion) {
  (void)csPin;
  memset(motion, 0, sizeof *motion);
  const float whole_x = truncf(flow_counts[0]), whole_y = truncf(flow_counts[1]);
  flow_counts[0] -= whole_x;
  flow_counts[1] -= whole_y;
  motion->motion = flow_motion ? 0xb0 : 0x30;
  motion->deltaX = (int16_t)whole_x;
  motion->deltaY = (int16_t)whole_y;
  motion->squal = 80;
  motion->rawDataSum = 64;
  motion->maxRawData = 120;
  motion->minRawData = 20;
  motion->shutter = 1000;
  flow_motion = false;
}

/* --- the VL53L1x ------------------------------------------------------------------- */

#define TOF_OUT_OF_RANGE_MM 8190

static bool tof_measuring, tof_ready;
static int16_t tof_range_mm = TOF_OUT_OF_RANGE_MM;
static uint8_t tof_status = VL53L1_RANGESTATUS_SIGNAL_FAIL;

bool vl53l1xInit(VL53L1_Dev_t *pdev, I2C_Dev *I2Cx) {
  (void)pdev;
  (void)I2Cx;
  tof_measuring = tof_ready = false;
  return flow_fitted();
}

VL53L1_Error VL53L1_SetDistanceMode(VL53L1_DEV Dev, VL53L1_DistanceModes DistanceMode) {
  (void)Dev;
  (void)DistanceMode;
  return VL53L1_ERROR_NONE;
}

VL53L1_Error VL53L1_SetMeasurementTimingBudgetMicroSeconds(
    VL53L1_DEV Dev, uint32_t MeasurementTimingBudgetMicroSeconds) {
  (void)Dev;
  (void)MeasurementTimingBudgetMicroSeconds;
  return VL53L1_ERROR_NONE;
}

VL53L1_Error VL53L1_StartMeasurement(VL53L1_DEV Dev) {
  (void)Dev;
  tof_measuring = true;
  tof_ready = false;
  return VL53L1_ERROR_NONE;
}

VL53L1_Error VL53L1_StopMeasurement(VL53L1_DEV Dev) {
  (void)Dev;
  tof_measuring = false;
  return VL53L1_ERROR_NONE;
}

VL53L1_Error VL53L1_GetMeasurementDataReady(VL53L1_DEV Dev, uint8_t *pMeasurementDataReady) {
  (void)Dev;
  *pMeasurementDataReady = tof_measuring && tof_ready ? 1 : 0;
  return VL53L1_ERROR_NONE;
}

VL53L1_Error VL53L1_GetRangingMeasurementData(VL53L1_DEV Dev,
                                              VL53L1_RangingMeasurementData_t *data) {
  (void)Dev;
  memset(data, 0, sizeof *data);
  data->RangeMilliMeter = tof_range_mm;
  data->RangeStatus = tof_status;
  return VL53L1_ERROR_NONE;
}

/* --- this tick's samples --------------------------------------------------------------- */

void crazysim_fw_decks_tick(const crazysim_fw_input *in) {
  if (deck_count == 0) return;
  if (in->flow_fresh) {
    /* The driver flips the chip's axes for the deck's mounting (dpixelx = -deltaY,
     * dpixely = -deltaX): the chip saw the inverse. */
    flow_counts[0] += -in->flow_dpixel[1];
    flow_counts[1] += -in->flow_dpixel[0];
    flow_motion = true;
  }
  if (in->tof_fresh) {
    if (isfinite(in->tof_m) && in->tof_m >= 0 && in->tof_m * 1000.0f < TOF_OUT_OF_RANGE_MM) {
      tof_range_mm = (int16_t)lrintf(in->tof_m * 1000.0f);
      tof_status = VL53L1_RANGESTATUS_RANGE_VALID;
    } else {
      tof_range_mm = TOF_OUT_OF_RANGE_MM;
      tof_status = VL53L1_RANGESTATUS_SIGNAL_FAIL;
    }
    tof_ready = true;
  }
}
