/* The Cortex-M4 core names (CMSIS core_cm4.h's interface) that the checkout's stm32f4xx.h
 * and the portable firmware code use, for a host build: written for crazysim, no CMSIS
 * code. The core's registers are plain objects of the simulation platform (declared here,
 * defined by the platform layer when the firmware is linked), so code that reads DWT's
 * cycle counter or writes SCB compiles; the drivers that program them are not built. */
#ifndef CRAZYSIM_CORE_CM4_H
#define CRAZYSIM_CORE_CM4_H

#include <stdint.h>

#ifdef __cplusplus
#define __I volatile
#else
#define __I volatile const
#endif
#define __O volatile
#define __IO volatile
#define __IM volatile const
#define __OM volatile
#define __IOM volatile

#define __ASM __asm
#define __INLINE inline
#define __STATIC_INLINE static inline
#define __STATIC_FORCEINLINE static inline __attribute__((always_inline))
#define __NO_RETURN __attribute__((noreturn))
#define __USED __attribute__((used))
#define __WEAK __attribute__((weak))
#define __PACKED __attribute__((packed))
#define __ALIGNED(x) __attribute__((aligned(x)))
#define __RESTRICT __restrict

#define __CM4_CMSIS_VERSION_MAIN 0x04
#define __CM4_CMSIS_VERSION_SUB 0x00
#define __CORTEX_M 0x04
#ifndef __NVIC_PRIO_BITS
#define __NVIC_PRIO_BITS 4
#endif

typedef struct {
  __IO uint32_t ISER[8];
  uint32_t reserved0[24];
  __IO uint32_t ICER[8];
  uint32_t reserved1[24];
  __IO uint32_t ISPR[8];
  uint32_t reserved2[24];
  __IO uint32_t ICPR[8];
  uint32_t reserved3[24];
  __IO uint32_t IABR[8];
  uint32_t reserved4[56];
  __IO uint8_t IP[240];
  uint32_t reserved5[644];
  __O uint32_t STIR;
} NVIC_Type;

typedef struct {
  __I uint32_t CPUID;
  __IO uint32_t ICSR, VTOR, AIRCR, SCR, CCR;
  __IO uint8_t SHP[12];
  __IO uint32_t SHCSR, CFSR, HFSR, DFSR, MMFAR, BFAR, AFSR;
  __I uint32_t PFR[2];
  __I uint32_t DFR, ADR;
  __I uint32_t MMFR[4];
  __I uint32_t ISAR[5];
  uint32_t reserved0[5];
  __IO uint32_t CPACR;
} SCB_Type;

typedef struct {
  __IO uint32_t CTRL, LOAD, VAL;
  __I uint32_t CALIB;
} SysTick_Type;

typedef struct {
  __IO uint32_t CTRL, CYCCNT, CPICNT, EXCCNT, SLEEPCNT, LSUCNT, FOLDCNT;
  __I uint32_t PCSR;
  __IO uint32_t COMP0, MASK0, FUNCTION0;
} DWT_Type;

typedef struct {
  __IO uint32_t DHCSR;
  __O uint32_t DCRSR;
  __IO uint32_t DCRDR, DEMCR;
} CoreDebug_Type;

typedef struct {
  __O union {
    __O uint8_t u8;
    __O uint16_t u16;
    __O uint32_t u32;
  } PORT[32];
  uint32_t reserved0[864];
  __IO uint32_t TER;
  uint32_t reserved1[15];
  __IO uint32_t TPR;
  uint32_t reserved2[15];
  __IO uint32_t TCR;
} ITM_Type;

extern NVIC_Type crazysim_core_nvic;
extern SCB_Type crazysim_core_scb;
extern SysTick_Type crazysim_core_systick;
extern DWT_Type crazysim_core_dwt;
extern CoreDebug_Type crazysim_core_debug;
extern ITM_Type crazysim_core_itm;
#define NVIC (&crazysim_core_nvic)
#define SCB (&crazysim_core_scb)
#define SysTick (&crazysim_core_systick)
#define DWT (&crazysim_core_dwt)
#define CoreDebug (&crazysim_core_debug)
#define ITM (&crazysim_core_itm)

#define SCB_AIRCR_VECTKEY_Pos 16U
#define SCB_AIRCR_SYSRESETREQ_Msk (1UL << 2U)
#define SCB_ICSR_VECTACTIVE_Msk 0x1FFUL
#define SCB_SCR_SLEEPDEEP_Msk (1UL << 2U)
#define SCB_CFSR_MEMFAULTSR_Msk 0xFFUL
#define CoreDebug_DEMCR_TRCENA_Msk (1UL << 24U)
#define CoreDebug_DHCSR_C_DEBUGEN_Msk 1UL
#define DWT_CTRL_CYCCNTENA_Msk 1UL
#define SysTick_CTRL_ENABLE_Msk 1UL
#define SysTick_CTRL_TICKINT_Msk (1UL << 1U)
#define SysTick_CTRL_CLKSOURCE_Msk (1UL << 2U)
#define SysTick_CTRL_COUNTFLAG_Msk (1UL << 16U)
#define SysTick_LOAD_RELOAD_Msk 0xFFFFFFUL

/* Interrupts are simulation events: masking them has nothing to mask. */
__STATIC_INLINE void __enable_irq(void) {}
__STATIC_INLINE void __disable_irq(void) {}
__STATIC_INLINE void __enable_fault_irq(void) {}
__STATIC_INLINE void __disable_fault_irq(void) {}
__STATIC_INLINE uint32_t __get_PRIMASK(void) { return 0; }
__STATIC_INLINE void __set_PRIMASK(uint32_t v) { (void)v; }
__STATIC_INLINE uint32_t __get_BASEPRI(void) { return 0; }
__STATIC_INLINE void __set_BASEPRI(uint32_t v) { (void)v; }
__STATIC_INLINE uint32_t __get_IPSR(void) { return 0; }
__STATIC_INLINE uint32_t __get_CONTROL(void) { return 0; }
__STATIC_INLINE uint32_t __get_MSP(void) { return 0; }
__STATIC_INLINE uint32_t __get_PSP(void) { return 0; }
__STATIC_INLINE void __set_MSP(uint32_t v) { (void)v; }
__STATIC_INLINE void __NOP(void) {}
__STATIC_INLINE void __WFI(void) {}
__STATIC_INLINE void __WFE(void) {}
__STATIC_INLINE void __SEV(void) {}
__STATIC_INLINE void __ISB(void) { __asm volatile("" ::: "memory"); }
__STATIC_INLINE void __DSB(void) { __asm volatile("" ::: "memory"); }
__STATIC_INLINE void __DMB(void) { __asm volatile("" ::: "memory"); }
__STATIC_INLINE uint32_t __REV(uint32_t v) { return __builtin_bswap32(v); }
__STATIC_INLINE uint32_t __REV16(uint32_t v) {
  return ((v & 0xFF00FF00UL) >> 8) | ((v & 0x00FF00FFUL) << 8);
}
__STATIC_INLINE int32_t __REVSH(int32_t v) { return (int16_t)__builtin_bswap16((uint16_t)v); }
__STATIC_INLINE uint32_t __RBIT(uint32_t v) {
  uint32_t r = 0;
  for (int i = 0; i < 32; ++i) r |= ((v >> i) & 1U) << (31 - i);
  return r;
}
__STATIC_INLINE uint8_t __CLZ(uint32_t v) { return v ? (uint8_t)__builtin_clz(v) : 32; }
#define __BKPT(value) ((void)(value))

/* The NVIC (simulated interrupt controller state, in crazysim_core_nvic). */
void NVIC_EnableIRQ(IRQn_Type IRQn);
void NVIC_DisableIRQ(IRQn_Type IRQn);
void NVIC_SetPendingIRQ(IRQn_Type IRQn);
void NVIC_ClearPendingIRQ(IRQn_Type IRQn);
uint32_t NVIC_GetPendingIRQ(IRQn_Type IRQn);
void NVIC_SetPriority(IRQn_Type IRQn, uint32_t priority);
uint32_t NVIC_GetPriority(IRQn_Type IRQn);
void NVIC_SetPriorityGrouping(uint32_t PriorityGroup);
uint32_t NVIC_EncodePriority(uint32_t PriorityGroup, uint32_t PreemptPriority,
                             uint32_t SubPriority);
/* A software reset request: the simulated drone reboots. */
__NO_RETURN void NVIC_SystemReset(void);
uint32_t SysTick_Config(uint32_t ticks);

#endif /* CRAZYSIM_CORE_CM4_H */
