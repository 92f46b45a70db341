/* The simulated devices' hooks for fw_host.c: each device file (fw_motors.c, fw_imu.c,
 * fw_nrf51.c, fw_decks.c, fw_board.c) restates a chip or a driver's interface for the firmware
 * above it and gives the host these calls. */
#ifndef CRAZYSIM_FW_DEVICES_H
#define CRAZYSIM_FW_DEVICES_H

#include <stdint.h>

#include "crazysim_fw_host.h"

/* fw_motors.c */
void crazysim_fw_motors_off(void);
void crazysim_fw_motors(uint16_t out[4]);
/* fw_imu.c: the data-ready interrupt of the gyro with this tick's sample. */
void crazysim_fw_imu_interrupt(const crazysim_fw_input *input);
int crazysim_fw_imu_calibrated(void);
/* fw_nrf51.c: the nRF51's side of syslink. */
void crazysim_fw_nrf_tick(const crazysim_fw_input *input);
int crazysim_fw_radio_send(const uint8_t *packet, int size, int broadcast);
int crazysim_fw_radio_take(uint8_t *packet);
/* fw_decks.c: the fitted decks' one-wire memories and the flow deck's chips. */
void crazysim_fw_decks_configure(uint32_t fitted);
int crazysim_fw_decks_count(void);
int crazysim_fw_decks_serial(int deck, uint8_t serial[8]);
int crazysim_fw_decks_read(int deck, int address, int length, uint8_t *out);
void crazysim_fw_decks_tick(const crazysim_fw_input *input);
/* fw_board.c */
void crazysim_fw_usec_advance(void);
int crazysim_fw_system_started(void);

#endif /* CRAZYSIM_FW_DEVICES_H */
