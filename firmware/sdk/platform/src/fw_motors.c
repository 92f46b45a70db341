/* The motors (the real motors.c drives four brushed motors through timer PWM): the ratio
 * motorsSetRatio sets is what the world's rotors get (crazysim_fw_motors), as a PWM duty
 * 0..65535. Restated from the driver's interface and behaviour: the motorPowerSet
 * override params, the motor.m1..m4 logs, the start-up test that runs each motor for
 * 50 ms, the battery compensation. Beeps (the motors as a speaker) move no air here. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "FreeRTOS.h"
#include "fw_devices.h"
#include "log.h"
#include "motors.h"
#include "param.h"
#include "platform_defaults.h"
#include "pm.h"
#include "task.h"

/* Only their addresses are used (platform_cf2.c's configuration points at the map). */
const MotorPerifDef *motorMapDefaultBrushed[NBR_OF_MOTORS];
const uint16_t testsound[NBR_OF_MOTORS];

static bool is_init;
static uint8_t power_set_enable;          /* motorPowerSet.enable: 0 off, 1 each, 2 all as m1 */
static uint16_t power_set[NBR_OF_MOTORS]; /* motorPowerSet.m1..m4 */
static uint16_t ratios[NBR_OF_MOTORS];    /* motor.m1..m4: what the motors get */

void crazysim_fw_motors_off(void) {
  for (int i = 0; i < NBR_OF_MOTORS; ++i) ratios[i] = 0;
}

void crazysim_fw_motors(uint16_t out[4]) {
  for (int i = 0; i < NBR_OF_MOTORS; ++i) out[i] = ratios[i];
}

void motorsInit(const MotorPerifDef **motorMapSelect) {
  (void)motorMapSelect;
  crazysim_fw_motors_off();
  is_init = true;
}

void motorsStop(void) {
  for (uint32_t i = 0; i < NBR_OF_MOTORS; ++i) motorsSetRatio(i, 0);
}

/* As the driver: the override params replace the requested ratio; mode 3 (a test of the
 * battery compensation) drives every motor with motorPowerSet.m1 compensated for a
 * low-passed battery voltage. */
void motorsSetRatio(uint32_t id, uint16_t ithrust) {
  if (!is_init || id >= NBR_OF_MOTORS) return;
  uint16_t ratio = ithrust;
  if (power_set_enable == 1) {
    ratio = power_set[id];
  } else if (power_set_enable == 2) {
    ratio = power_set[0];
  } else if (power_set_enable == 3) {
    static float supply = 4.2f;
    if (id == 0) supply = supply + 0.01f * (pmGetBatteryVoltage() - supply);
    const uint32_t uncapped = (uint32_t)motorsCompensateBatteryVoltage(id, power_set[0], supply);
    ratio = uncapped > UINT16_MAX ? UINT16_MAX : (uint16_t)uncapped;
  }
  ratios[id] = ratio;
}

uint16_t motorsGetRatio(uint32_t id) { return id < NBR_OF_MOTORS ? ratios[id] : 0; }

/* The start-up test: each motor in turn at 20 % for 50 ms, then 150 ms off. */
bool motorsTest(void) {
  for (uint32_t i = 0; i < NBR_OF_MOTORS; ++i) {
    motorsSetRatio(i, MOTORS_TEST_RATIO);
    vTaskDelay(M2T(MOTORS_TEST_ON_TIME_MS));
    motorsSetRatio(i, 0);
    vTaskDelay(M2T(MOTORS_TEST_DELAY_TIME_MS));
  }
  return is_init;
}

void motorsBeep(int id, bool enable, uint16_t frequency, uint16_t ratio) {
  (void)id;
  (void)enable;
  (void)frequency;
  (void)ratio;
}

void motorsResetESCs(void) {}

/* The PWM ratio that gives `iThrust` (as a fraction of 65535 of THRUST_MAX) at
 * `supplyVoltage`: the motor voltage from the cubic voltage-to-thrust fit of
 * platform_defaults (VMOTOR2THRUST0..3), solved in closed form (Cardano), over the supply.
 * Below 2 V (a broken reading) or below THRUST_MIN (where the inverse is not unique): 0.
 * Without CONFIG_ENABLE_THRUST_BAT_COMPENSATED the thrust passes unchanged. */
float motorsCompensateBatteryVoltage(uint32_t id, float iThrust, float supplyVoltage) {
  (void)id;
#ifdef CONFIG_ENABLE_THRUST_BAT_COMPENSATED
  if (supplyVoltage < 2.0f) return 0.0f;
  const float thrust = (iThrust / 65535.0f) * THRUST_MAX;
  if (thrust < THRUST_MIN) return 0.0f;
  const float a3 = VMOTOR2THRUST3, a2 = VMOTOR2THRUST2, a1 = VMOTOR2THRUST1, a0 = VMOTOR2THRUST0;
  const float p = -a2 / (3 * a3);
  const float q = p * p * p + (a2 * a1 - 3 * a3 * (a0 - thrust)) / (6 * a3 * a3);
  const float r = a1 / (3 * a3);
  const float s = r - p * p;
  const float root = sqrtf(q * q + s * s * s);
  const float volts = cbrtf(q + root) + cbrtf(q - root) + p;
  return UINT16_MAX * (volts / supplyVoltage);
#else
  (void)supplyVoltage;
  return iThrust;
#endif
}

static const MotorHealthTestDef brushed_health = {
    .onPeriodMsec = HEALTH_BRUSHED_ON_PERIOD_MSEC,
    .offPeriodMsec = HEALTH_BRUSHED_OFF_PERIOD_MSEC,
    .varianceMeasurementStartMsec = HEALTH_BRUSHED_VARIANCE_START_MSEC,
    .onPeriodPWMRatioProp = HEALTH_BRUSHED_PROP_ON_PERIOD_PWM_RATIO,
    .onPeriodPWMRatioBat = HEALTH_BRUSHED_BAT_ON_PERIOD_PWM_RATIO,
};

const MotorHealthTestDef *motorsGetHealthTestSettings(uint32_t id) {
  (void)id;
  return &brushed_health;
}

PARAM_GROUP_START(motorPowerSet)
PARAM_ADD_CORE(PARAM_UINT8, enable, &power_set_enable)
PARAM_ADD_CORE(PARAM_UINT16, m1, &power_set[0])
PARAM_ADD_CORE(PARAM_UINT16, m2, &power_set[1])
PARAM_ADD_CORE(PARAM_UINT16, m3, &power_set[2])
PARAM_ADD_CORE(PARAM_UINT16, m4, &power_set[3])
PARAM_GROUP_STOP(motorPowerSet)

LOG_GROUP_START(motor)
LOG_ADD_CORE(LOG_UINT16, m1, &ratios[0])
LOG_ADD_CORE(LOG_UINT16, m2, &ratios[1])
LOG_ADD_CORE(LOG_UINT16, m3, &ratios[2])
LOG_ADD_CORE(LOG_UINT16, m4, &ratios[3])
LOG_GROUP_STOP(motor)
