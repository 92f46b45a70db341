/* The interface between crazysim and one drone's copy of a linked checkout (firmware.so):
 * what the host finds by name (dlsym) and calls, from one thread, tick by tick. C, so that
 * both the platform layer (C, built with the checkout) and crazysim (C++) read it.
 * Units: SI except where a field says otherwise (the IMU's deg/s and g, as the chips
 * deliver them). */
#ifndef CRAZYSIM_FW_HOST_H
#define CRAZYSIM_FW_HOST_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a declaration below changes; the host refuses another number. */
#define CRAZYSIM_FW_HOST_ABI 2

/* One 1 ms tick of what the simulated chips measure. */
typedef struct {
  float gyro_dps[3]; /* body-frame angular rate, deg/s (the BMI088 gyro) */
  float acc_g[3];    /* body-frame specific force, g (the BMI088 accelerometer) */
  int baro_fresh;    /* a new barometer sample this tick (the BMP388 at 50 Hz) */
  float baro_asl_m;  /* its altitude, m (given as the pressure that reads this altitude) */
  float vbat_v;      /* the battery's terminal voltage, V (the nRF51 reports it) */
  uint8_t rssi;      /* the link's signal strength as the nRF51 reports it, -dBm */
  /* A client is connected and polls (a Crazyradio sends a packet every millisecond; when
   * it has nothing to send, a null packet, whose acknowledgement carries the drone's next
   * downlink packet): 1 delivers a null CRTP packet (0xff) in a tick that brings no other. */
  int radio_poll;
  /* The flow deck's two chips, when the config fitted it (CRAZYSIM_FW_DECK_FLOW2): */
  int flow_fresh;       /* a new optical-flow sample this tick (the PMW3901 at 100 Hz) */
  float flow_dpixel[2]; /* its motion in counts over the sample, in the axes the Kalman
                         * filter's flow model reads them (flowData.dpixelx, dpixely: the
                         * driver's view after its mounting flip) */
  int tof_fresh;        /* a new range this tick (the VL53L1 at 40 Hz) */
  float tof_m;          /* the range along the body's -z axis, m; +inf: nothing in range */
} crazysim_fw_input;

/* The drone's identity, written into its EEPROM's config block before boot (as a drone
 * configured with the Crazyflie client is): the radio channel (0..125), data rate (0 250K,
 * 1 1M, 2 2M) and 40-bit address. Its last byte is the drone's id in packed localization
 * broadcasts. */
typedef struct {
  uint8_t radio_channel;
  uint8_t radio_datarate;
  uint64_t radio_address;
  uint32_t decks; /* CRAZYSIM_FW_DECK_* bits: the decks on its connectors, which the
                   * one-wire scan finds (their memories as Bitcraze programs them) */
} crazysim_fw_config;

/* The decks the platform simulates beneath the checkout's own deck drivers. */
#define CRAZYSIM_FW_DECK_FLOW2 0x1u /* the Flow deck v2 (bcFlow2: PMW3901 + VL53L1x) */

/* The functions, by name (the host takes each with dlsym): */
/* Before boot: the config block in the EEPROM (without it the firmware writes its defaults,
 * channel 80, 2M, address 0xE7E7E7E7E7, as on a new drone). */
typedef void (*crazysim_fw_configure_fn)(const crazysim_fw_config *config);
typedef int (*crazysim_fw_abi_fn)(void);
/* Boots the firmware as its main() does: maps the simulated chip's identification
 * memory, runs platformInit() (CF21 from the chip's OTP), creates the system task, starts
 * the scheduler and runs every task until all are blocked. 0: booted; otherwise the
 * platform refused (the fault text says why). */
typedef int (*crazysim_fw_boot_fn)(void);
/* One tick: the tick count advances, due timers and delays wake, the sensor interrupt
 * fires with `input`, the nRF51 delivers what the air brought (or polls), every task runs
 * until all are blocked, then the idle hook runs once. */
typedef void (*crazysim_fw_step_fn)(const crazysim_fw_input *input);
/* A CRTP packet from the air (header byte then payload, `size` <= 32 bytes), delivered by
 * the next step; `broadcast` as a radio broadcast. 0 when the nRF51's queue is full (the
 * packet is lost, as over the air). */
typedef int (*crazysim_fw_radio_send_fn)(const uint8_t *packet, int size, int broadcast);
/* The next CRTP packet the firmware sent to the air (header byte then payload) into
 * `packet` (32 bytes); its size, or -1 when none is waiting. */
typedef int (*crazysim_fw_radio_take_fn)(uint8_t *packet);
/* The four motors' PWM ratios (0..65535, M1..M4) as motorsSetRatio last set them. */
typedef void (*crazysim_fw_motors_fn)(uint16_t out[4]);
/* Is the firmware up: the self test passed, the system started, the sensors calibrated. */
typedef int (*crazysim_fw_ready_fn)(void);
/* Why the firmware stopped (after a SIGABRT the platform raised): a kind
 * ("firmware_assert", "firmware_malloc_failed", "firmware_reset", ...) and a sentence
 * naming the firmware's file:line where there is one; "" when it did not stop. */
typedef const char *(*crazysim_fw_fault_fn)(void);
/* Perfect positioning: a pose measurement (world frame, m; quaternion x, y, z, w; their
 * standard deviations) to the estimator's queue, as the localization service enqueues an
 * external pose from CRTP. */
typedef void (*crazysim_fw_enqueue_pose_fn)(const float pos_m[3], const float quat_xyzw[4],
                                            float std_pos_m, float std_quat);
/* Before the host unloads the module: every task's stack is unmapped (they are mappings of
 * their own, which unloading the module would not give back). */
typedef void (*crazysim_fw_release_fn)(void);
/* The task whose stack guard page holds `address` (a stack overflow), or NULL. */
typedef const char *(*crazysim_fw_stack_owner_fn)(uintptr_t address);
/* Bytes of console text the firmware printed since the last call (consolePutchar's
 * output as its CRTP console packets carry it), into `buffer`; its length. */

#ifdef __cplusplus
}
#endif

#endif /* CRAZYSIM_FW_HOST_H */
