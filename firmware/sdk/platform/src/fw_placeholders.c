/* Every function the link of a checkout needs whose simulation does not exist yet: each
 * aborts with "crazysim platform: <name> is not simulated yet" (crazysim_fw_platform.h).
 * None is reached while the module is only loaded and its tables read
 * (`crazysim firmware toc`); each is a step of docs/firmware-in-the-loop.md, "Status".
 * This file includes no firmware header: a placeholder never returns, so it is defined
 * without its real parameters. */
#include "crazysim_fw_platform.h"

/* The scheduler: task creation, delays, yielding, the system state. */
CRAZYSIM_FW_PLACEHOLDER(xTaskCreate)
CRAZYSIM_FW_PLACEHOLDER(xTaskCreateStatic)
CRAZYSIM_FW_PLACEHOLDER(vTaskDelete)
CRAZYSIM_FW_PLACEHOLDER(vTaskDelay)
CRAZYSIM_FW_PLACEHOLDER(vTaskDelayUntil)
CRAZYSIM_FW_PLACEHOLDER(vTaskSetApplicationTaskTag)
CRAZYSIM_FW_PLACEHOLDER(uxTaskGetSystemState)
CRAZYSIM_FW_PLACEHOLDER(crazysim_fw_yield)

/* Motors (motors.c): the simulated ESC/PWM output. */
CRAZYSIM_FW_PLACEHOLDER(motorsInit)
CRAZYSIM_FW_PLACEHOLDER(motorsSetRatio)
CRAZYSIM_FW_PLACEHOLDER(motorsGetRatio)
CRAZYSIM_FW_PLACEHOLDER(motorsStop)
CRAZYSIM_FW_PLACEHOLDER(motorsTest)
CRAZYSIM_FW_PLACEHOLDER(motorsBeep)
CRAZYSIM_FW_PLACEHOLDER(motorsResetESCs)
CRAZYSIM_FW_PLACEHOLDER(motorsCompensateBatteryVoltage)
CRAZYSIM_FW_PLACEHOLDER(motorsGetHealthTestSettings)
/* Two data tables of motors.c whose addresses portable code takes: the default brushed
 * motor map (NBR_OF_MOTORS = 4 pointers to the timers' pin maps; platform_cf2.c's
 * configuration points at it, only motorsInit reads it) and the test-beep tones (4
 * uint16_t; only motorsBeep's callers read them). Zeroed: the readers are placeholders. */
const void *const motorMapDefaultBrushed[4];
const unsigned short testsound[4];

/* The sensor chip drivers (the Bosch BMI088/BMP3xx and MPU9250/LPS25H sensor sets of
 * sensors.c's table): the simulated IMU and barometer replace them. */
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxInit_I2C)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxTest)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxAreCalibrated)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxManufacturingTest)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxAcquire)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxWaitDataReady)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxReadGyro)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxReadAcc)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxReadMag)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxReadBaro)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxSetAccMode)
CRAZYSIM_FW_PLACEHOLDER(sensorsBmi088Bmp3xxDataAvailableCallback)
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

/* The nRF51 link (syslink over UART6), the debug UARTs, USB. */
CRAZYSIM_FW_PLACEHOLDER(uartslkInit)
CRAZYSIM_FW_PLACEHOLDER(uartslkEnableIncoming)
CRAZYSIM_FW_PLACEHOLDER(uartslkGetPacketBlocking)
CRAZYSIM_FW_PLACEHOLDER(uartslkSendDataDmaBlocking)
CRAZYSIM_FW_PLACEHOLDER(uartSyslinkDumpDebugProbe)
CRAZYSIM_FW_PLACEHOLDER(uart1Init)
CRAZYSIM_FW_PLACEHOLDER(uart1Getchar)
CRAZYSIM_FW_PLACEHOLDER(uart1QueueMaxLength)
CRAZYSIM_FW_PLACEHOLDER(uart1SendDmaIfAvailable)
CRAZYSIM_FW_PLACEHOLDER(uart1bytesAvailable)
CRAZYSIM_FW_PLACEHOLDER(uart2Init)
CRAZYSIM_FW_PLACEHOLDER(uart2GetData)
CRAZYSIM_FW_PLACEHOLDER(uart2GetDataWithTimeout)
CRAZYSIM_FW_PLACEHOLDER(uart2SendData)
CRAZYSIM_FW_PLACEHOLDER(usbInit)
CRAZYSIM_FW_PLACEHOLDER(usbResumeRx)
CRAZYSIM_FW_PLACEHOLDER(usbSendData)

/* Storage, buses and the board: the EEPROM, I2C, LEDs, ADC, EXTI/NVIC set-up, watchdog,
 * the TIM7 microsecond clock, CPPM input, the micro-SD deck's logging. */
CRAZYSIM_FW_PLACEHOLDER(eepromInit)
CRAZYSIM_FW_PLACEHOLDER(eepromTest)
CRAZYSIM_FW_PLACEHOLDER(eepromTestConnection)
CRAZYSIM_FW_PLACEHOLDER(eepromReadBuffer)
CRAZYSIM_FW_PLACEHOLDER(eepromWriteBuffer)
CRAZYSIM_FW_PLACEHOLDER(i2cdevInit)
CRAZYSIM_FW_PLACEHOLDER(ledInit)
CRAZYSIM_FW_PLACEHOLDER(ledTest)
CRAZYSIM_FW_PLACEHOLDER(ledSet)
CRAZYSIM_FW_PLACEHOLDER(ledShowFaultPattern)
CRAZYSIM_FW_PLACEHOLDER(adcInit)
CRAZYSIM_FW_PLACEHOLDER(analogReadVoltage)
CRAZYSIM_FW_PLACEHOLDER(extiInit)
CRAZYSIM_FW_PLACEHOLDER(nvicInit)
CRAZYSIM_FW_PLACEHOLDER(watchdogInit)
CRAZYSIM_FW_PLACEHOLDER(watchdogNormalStartTest)
CRAZYSIM_FW_PLACEHOLDER(IWDG_ReloadCounter)
CRAZYSIM_FW_PLACEHOLDER(usecTimerInit)
CRAZYSIM_FW_PLACEHOLDER(usecTimestamp)
CRAZYSIM_FW_PLACEHOLDER(cppmInit)
CRAZYSIM_FW_PLACEHOLDER(cppmIsAvailible)
CRAZYSIM_FW_PLACEHOLDER(cppmGetTimestamp)
CRAZYSIM_FW_PLACEHOLDER(cppmConvert2Float)
CRAZYSIM_FW_PLACEHOLDER(cppmConvert2uint16)
CRAZYSIM_FW_PLACEHOLDER(usddeckLoggingEnabled)
CRAZYSIM_FW_PLACEHOLDER(usddeckLoggingMode)
CRAZYSIM_FW_PLACEHOLDER(usddeckFrequency)
CRAZYSIM_FW_PLACEHOLDER(usddeckTriggerLogging)

/* Deck drivers and flashers the portable code calls: the Loco deck's LPP, the Lighthouse
 * deck's FPGA boot, the AI deck's CPX bootloader, the deck I2C DFU, the USB passthrough. */
CRAZYSIM_FW_PLACEHOLDER(lpsSendLppShort)
CRAZYSIM_FW_PLACEHOLDER(lighthouseDeckFlasherCheckVersionAndBoot)
CRAZYSIM_FW_PLACEHOLDER(cpxBootloaderMessage)
CRAZYSIM_FW_PLACEHOLDER(dfu_i2c_read)
CRAZYSIM_FW_PLACEHOLDER(dfu_i2c_write)
CRAZYSIM_FW_PLACEHOLDER(passthroughInit)
