/* The hardware objects the portable code names directly, as plain per-drone memory:
 * the Cortex-M core registers core_cm4.h maps NVIC/SCB/DWT/CoreDebug/SysTick/ITM to, the
 * NVIC's enable bits, and the two I2C bus objects (I2C1_DEV/I2C3_DEV are their addresses;
 * the drivers that would use them are replaced, so only their addresses matter). */
#include "crazysim_fw_platform.h"
#include "i2c_drv.h"
#include "stm32f4xx.h"

NVIC_Type crazysim_core_nvic;
SCB_Type crazysim_core_scb;
SysTick_Type crazysim_core_systick;
DWT_Type crazysim_core_dwt;
CoreDebug_Type crazysim_core_debug;
ITM_Type crazysim_core_itm;

I2cDrv deckBus;
I2cDrv sensorsBus;

void NVIC_EnableIRQ(IRQn_Type IRQn) {
  if (IRQn >= 0) crazysim_core_nvic.ISER[IRQn >> 5] |= 1u << (IRQn & 31);
}
void NVIC_DisableIRQ(IRQn_Type IRQn) {
  if (IRQn >= 0) crazysim_core_nvic.ISER[IRQn >> 5] &= ~(1u << (IRQn & 31));
}
