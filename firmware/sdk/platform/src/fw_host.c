/* The host's side of a drone's firmware module (crazysim_fw_host.h): boot, the tick, the
 * radio's two directions, the motors, and why the firmware stopped. Also the simulated
 * STM32F405's identification memory that the firmware reads by address. */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>

#include "FreeRTOS.h"
#include "crazysim_fw_host.h"
#include "crazysim_fw_platform.h"
#include "estimator.h"
#include "fw_devices.h"
#include "fw_sched.h"
#include "platform.h"
#include "system.h"
#include "task.h"

/* ASSERT and configASSERT call assertFail (cfassert.c). The link wraps every call to it
 * from the other objects (-Wl,--wrap=assertFail) so that the platform knows the
 * expression and file:line; the firmware's own assertFail then runs as on the drone
 * (the motors stop, the fault LEDs, and NVIC_SystemReset, which ends the flight). */
void __real_assertFail(char *exp, char *file, int line);
static char assert_where[320];
void __wrap_assertFail(char *exp, char *file, int line);
void __wrap_assertFail(char *exp, char *file, int line) {
  if (exp == NULL || exp[0] == '\0') {
    snprintf(assert_where, sizeof assert_where, "ASSERT_FAILED() at %s:%d", file ? file : "?",
             line);
  } else {
    snprintf(assert_where, sizeof assert_where, "ASSERT(%s) failed at %s:%d", exp,
             file ? file : "?", line);
  }
  __real_assertFail(exp, file, line);
  /* The firmware returns here only when CoreDebug says a debugger is attached; the
   * simulated chip has none, so NVIC_SystemReset stopped the drone already. */
  crazysim_fw_stop("firmware_assert", assert_where);
}

void NVIC_SystemReset(void) {
  if (assert_where[0] != '\0') crazysim_fw_stop("firmware_assert", assert_where);
  crazysim_fw_stop("firmware_reset",
                   "the firmware reset the MCU (NVIC_SystemReset): a reboot is not simulated");
}

/* --- the chip's identification memory ---------------------------------------------- */

/* The STM32F405's system memory holds the unique ID (0x1FFF7A10, 12 bytes), the flash size
 * in KiB (0x1FFF7A22) and the OTP blocks (0x1FFF7800, 16 x 32 bytes), whose first written
 * block names the device type ("0;CF21;R=D": a Crazyflie 2.1). config.h and
 * platform_stm32f4.c read them by address, so the region is mapped at its address, once
 * per process (every drone reads the same chip: these values only identify it), read-only.
 * The F1 addresses cpuid.c and info.c read (0x1FFFF7E0, 0x1FFFF7E8) are in the same
 * mapping and read as blank (0xFF). */
#define CHIP_BASE 0x1FFF7000UL
#define CHIP_END 0x20000000UL

static char refusal[256];

static int map_chip(void) {
  const size_t size = CHIP_END - CHIP_BASE;
  void *want = (void *)CHIP_BASE;
  void *got = mmap(want, size, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED_NOREPLACE, -1, 0);
  if (got == MAP_FAILED) {
    if (errno == EEXIST) return 0; /* another drone's copy mapped it */
    snprintf(refusal, sizeof refusal,
             "platform: cannot map the chip's identification memory at 0x%lx: %s", CHIP_BASE,
             strerror(errno));
    crazysim_fw_set_fault(refusal);
    return -1;
  }
  if (got != want) {
    munmap(got, size);
    snprintf(refusal, sizeof refusal,
             "platform: the chip's identification memory cannot be placed at 0x%lx", CHIP_BASE);
    crazysim_fw_set_fault(refusal);
    return -1;
  }
  unsigned char *chip = got;
  memset(chip, 0xff, size);
  static const char otp[] = "0;CF21;R=D";
  memcpy(chip + (0x1FFF7800UL - CHIP_BASE), otp, sizeof otp);
  static const unsigned char uid[12] = {0x43, 0x53, 0x49, 0x4d, 0x20, 0x00,
                                        0x32, 0x30, 0x32, 0x36, 0x00, 0x01};
  memcpy(chip + (0x1FFF7A10UL - CHIP_BASE), uid, sizeof uid);
  const uint16_t flash_kib = 1024;
  memcpy(chip + (0x1FFF7A22UL - CHIP_BASE), &flash_kib, sizeof flash_kib);
  mprotect(chip, size, PROT_READ);
  return 0;
}

/* --- boot and the tick ----------------------------------------------------------------- */

int crazysim_fw_abi(void) { return CRAZYSIM_FW_HOST_ABI; }

int crazysim_fw_boot(void) {
  if (map_chip() != 0) return 1;
  if (platformInit() != 0) {
    snprintf(refusal, sizeof refusal,
             "platform: platformInit() refused the simulated chip (device type \"CF21\")");
    crazysim_fw_set_fault(refusal);
    return 1;
  }
  systemLaunch();
  vTaskStartScheduler();
  crazysim_fw_sched_run();
  return 0;
}

void crazysim_fw_step(const crazysim_fw_input *input) {
  crazysim_fw_sched_tick();
  crazysim_fw_usec_advance();
  crazysim_fw_imu_interrupt(input);
  crazysim_fw_decks_tick(input);
  crazysim_fw_nrf_tick(input);
  crazysim_fw_sched_run();
  vApplicationIdleHook();
}

int crazysim_fw_ready(void) { return crazysim_fw_system_started() && crazysim_fw_imu_calibrated(); }

void crazysim_fw_enqueue_pose(const float pos_m[3], const float quat_xyzw[4], float std_pos_m,
                              float std_quat) {
  poseMeasurement_t m;
  memset(&m, 0, sizeof m);
  m.x = pos_m[0];
  m.y = pos_m[1];
  m.z = pos_m[2];
  m.quat.x = quat_xyzw[0];
  m.quat.y = quat_xyzw[1];
  m.quat.z = quat_xyzw[2];
  m.quat.w = quat_xyzw[3];
  m.stdDevPos = std_pos_m;
  m.stdDevQuat = std_quat;
  estimatorEnqueuePose(&m);
}
