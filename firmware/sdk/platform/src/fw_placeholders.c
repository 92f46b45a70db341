/* Every function the link of a checkout needs whose simulation does not exist yet: each
 * aborts with "crazysim platform: <name> is not simulated yet" (crazysim_fw_platform.h).
 * None is reached by a Crazyflie 2.1 without decks in cf2_defconfig (the flight tests
 * would stop on one); each is a step of docs/firmware-in-the-loop.md, "Status".
 * This file includes no firmware header: a placeholder never returns, so it is defined
 * without its real parameters. */
#include "crazysim_fw_platform.h"

/* The Crazyflie 2.0's sensor set (MPU9250/LPS25H) of sensors.c's table: the simulated chip
 * is a Crazyflie 2.1 (fw_imu.c is its BMI088/BMP388). */
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hInit)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hTest)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hAreCalibrated)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hManufacturingTest)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hAcquire)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hWaitDataReady)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hReadGyro)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hReadAcc)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hReadMag)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hReadBaro)
CRAZYSIM_FW_PLACEHOLDER(sensorsMpu9250Lps25hSetAccMode)

/* The debug UARTs (off in cf2_defconfig). */
CRAZYSIM_FW_PLACEHOLDER(uart1Init)
CRAZYSIM_FW_PLACEHOLDER(uart1Getchar)
CRAZYSIM_FW_PLACEHOLDER(uart1QueueMaxLength)
CRAZYSIM_FW_PLACEHOLDER(uart1SendDmaIfAvailable)
CRAZYSIM_FW_PLACEHOLDER(uart1bytesAvailable)
CRAZYSIM_FW_PLACEHOLDER(uart2Init)
CRAZYSIM_FW_PLACEHOLDER(uart2GetData)
CRAZYSIM_FW_PLACEHOLDER(uart2GetDataWithTimeout)
CRAZYSIM_FW_PLACEHOLDER(uart2SendData)

/* Deck flashers the portable code calls only with their deck: the Lighthouse deck's FPGA
 * boot, the AI deck's CPX bootloader, the deck I2C DFU. */
CRAZYSIM_FW_PLACEHOLDER(lighthouseDeckFlasherCheckVersionAndBoot)
CRAZYSIM_FW_PLACEHOLDER(cpxBootloaderMessage)
CRAZYSIM_FW_PLACEHOLDER(dfu_i2c_read)
CRAZYSIM_FW_PLACEHOLDER(dfu_i2c_write)
