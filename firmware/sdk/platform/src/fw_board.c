/* The rest of the board beneath the drivers, restated from the drivers' interfaces: the
 * 24AA64 EEPROM (8 KiB per drone, blank at power-on: configblockeeprom.c writes its
 * default block, storage.c formats its key-value store), the LEDs (their state kept),
 * the microsecond clock (simulated time: the tick's start), the watchdog (started by
 * systemStart(), which is how the platform knows the system started), the I2C buses and
 * the ADC (nothing on them: every chip the firmware talks to is simulated above its bus),
 * and the absent peripherals: no USB host, no CPPM receiver, no micro-SD deck, no
 * Loco deck, no debug UARTs. */
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "FreeRTOS.h"
#include "crazysim_fw_platform.h"
#include "eeprom.h"
#include "fw_devices.h"
#include "i2cdev.h"
#include "led.h"
#include "task.h"
#include "usec_time.h"

/* --- EEPROM ------------------------------------------------------------------------ */

#define EEPROM_BYTES (EEPROM_SIZE + 1)
static uint8_t eeprom[EEPROM_BYTES];
static bool eeprom_blank = true;

static void eeprom_power_on(void) {
  if (eeprom_blank) {
    memset(eeprom, 0xff, sizeof eeprom);
    eeprom_blank = false;
  }
}

bool eepromInit(I2C_Dev *i2cPort) {
  (void)i2cPort;
  eeprom_power_on();
  return true;
}
bool eepromTest(void) { return true; }
bool eepromTestConnection(void) { return true; }
bool eepromReadBuffer(uint8_t *buffer, uint16_t readAddr, uint16_t len) {
  eeprom_power_on();
  if ((uint32_t)readAddr + len > EEPROM_BYTES) return false;
  memcpy(buffer, eeprom + readAddr, len);
  return true;
}
bool eepromWriteBuffer(const uint8_t *buffer, uint16_t writeAddr, uint16_t len) {
  eeprom_power_on();
  if ((uint32_t)writeAddr + len > EEPROM_BYTES) return false;
  memcpy(eeprom + writeAddr, buffer, len);
  return true;
}

/* The config block as configblockeeprom.c lays out its version 1 at address 0: magic
 * 0x43427830, version, radio channel and data rate, calibration pitch and roll (0), the
 * address's upper byte and lower four bytes, and a byte that makes the sum of all bytes
 * before it modulo 256. */
void crazysim_fw_configure(const crazysim_fw_config *config) {
  eeprom_power_on();
  uint8_t block[21];
  const uint32_t magic = 0x43427830u;
  const float zero = 0.0f;
  const uint8_t upper = (uint8_t)(config->radio_address >> 32);
  const uint32_t lower = (uint32_t)(config->radio_address & 0xffffffffu);
  memcpy(block, &magic, 4);
  block[4] = 1;
  block[5] = config->radio_channel;
  block[6] = config->radio_datarate;
  memcpy(block + 7, &zero, 4);
  memcpy(block + 11, &zero, 4);
  block[15] = upper;
  memcpy(block + 16, &lower, 4);
  uint8_t sum = 0;
  for (int i = 0; i < 20; ++i) sum = (uint8_t)(sum + block[i]);
  block[20] = sum;
  memcpy(eeprom, block, sizeof block);
  crazysim_fw_decks_configure(config->decks);
}

/* --- LEDs ------------------------------------------------------------------------------ */

static uint8_t leds; /* bit i: led_t i on */

void ledInit(void) { leds = 0; }
bool ledTest(void) { return true; }
void ledSet(led_t led, bool value) {
  if ((int)led < 0 || led >= LED_NUM) return;
  if (value) {
    leds |= (uint8_t)(1u << led);
  } else {
    leds &= (uint8_t) ~(1u << led);
  }
}
/* assertFail's pattern: the red LEDs on, the others off. */
void ledShowFaultPattern(void) { leds = (uint8_t)((1u << LED_RED_L) | (1u << LED_RED_R)); }

/* --- time, the watchdog, the interrupt controller ---------------------------------- */

static uint64_t usec_now;

void crazysim_fw_usec_advance(void) { usec_now = (uint64_t)xTaskGetTickCount() * 1000u; }
void usecTimerInit(void) {}
uint64_t usecTimestamp(void) { return usec_now; }

static bool system_started;
void watchdogInit(void) { system_started = true; }
bool watchdogNormalStartTest(void) { return true; }
void IWDG_ReloadCounter(void) {}
int crazysim_fw_system_started(void) { return system_started; }

void extiInit(void) {}
void nvicInit(void) {}

/* --- buses and absent peripherals ----------------------------------------------------- */

int i2cdevInit(I2C_Dev *dev) {
  (void)dev;
  return 1;
}
void adcInit(void) {}
float analogReadVoltage(const uint32_t pin) {
  (void)pin;
  return 0.0f;
}
void passthroughInit(void) {}

void usbInit(void) {}
void usbResumeRx(void) {}
bool usbSendData(void *pkt) {
  (void)pkt;
  return false;
}

void cppmInit(void) {}
bool cppmIsAvailible(void) { return false; }
int cppmGetTimestamp(uint16_t *timestamp) {
  (void)timestamp;
  return 0;
}
float cppmConvert2Float(uint16_t timestamp, float min, float max, float deadband) {
  (void)timestamp;
  (void)max;
  (void)deadband;
  return min;
}
uint16_t cppmConvert2uint16(uint16_t timestamp) { return timestamp; }

bool usddeckLoggingEnabled(void) { return false; }
int usddeckLoggingMode(void) { return 0; }
int usddeckFrequency(void) { return 0; }
void usddeckTriggerLogging(void) {}

bool lpsSendLppShort(uint8_t destId, void *data, size_t length) {
  (void)destId;
  (void)data;
  (void)length;
  return false;
}
