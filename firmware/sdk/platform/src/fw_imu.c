/* The simulated sensor board of a Crazyflie 2.1: the BMI088 (gyro, accelerometer) and the
 * BMP388 barometer, as the entry of sensors.c's table that platform_cf2.c selects for a
 * CF21 (SensorImplementation_bmi088_bmp3xx, the sensorsBmi088Bmp3xx* functions). Only the
 * chips are simulated: the host's sample is quantised to the chips' registers (16-bit,
 * +-2000 deg/s and +-24 g, the ranges the real driver configures), and everything the real
 * driver does with the registers is restated here from its behaviour, so the firmware
 * above sees what the real driver would hand it:
 * - the gyro's data-ready interrupt at 1 kHz wakes the sensors task (SENSORS_TASK_PRI);
 * - the gyro bias: a ring of the last 512 raw samples; once it is full, its mean becomes
 *   the bias when every axis's variance (the integer mean of squares less the squared
 *   mean) is below 100 LSB^2 and more than 1 s of ticks has passed since the last
 *   estimate; sensorsAreCalibrated() says whether it has;
 * - the accelerometer scale: the mean magnitude of the first 200 samples after the bias
 *   was found;
 * - scaling, the airframe alignment (imu_sensors.imuPhi/Theta/Psi), the alignment to
 *   gravity (the config block's calibration roll and pitch), the 2-pole low-pass filters
 *   (80 Hz gyro, 30 Hz accelerometer; 500 Hz in ACC_MODE_PROPTEST) of the firmware's own
 *   filter.c;
 * - each sample to the estimator (estimatorEnqueue), the barometer every 20th tick
 *   (50 Hz), the one-item queues sensorsAcquire reads, the data-ready semaphore the
 *   stabilizer waits on.
 * Its params and logs are the driver's (imu_sensors.*, gyro.xRaw.., gyro.xVariance..). */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "FreeRTOS.h"
#include "configblock.h"
#include "estimator.h"
#include "filter.h"
#include "fw_devices.h"
#include "log.h"
#include "param.h"
#include "queue.h"
#include "semphr.h"
#include "sensors.h"
#include "sensors_bmi088_bmp3xx.h"
#include "static_mem.h"
#include "system.h"
#include "task.h"
#include "usec_time.h"

#define GYRO_DPS_PER_LSB ((2.0f * 2000.0f) / 65536.0f)
#define ACC_G_PER_LSB ((2.0f * 24.0f) / 65536.0f)
#define BIAS_SAMPLES 512
#define BIAS_VARIANCE_LSB2 100
#define BIAS_MIN_INTERVAL_MS 1000
#define ACC_SCALE_SAMPLES 200
#define BARO_EVERY_TICKS 20 /* 1000 Hz / 50 Hz */
#define STARTUP_MS 1000     /* the driver waits for the chips to start */

typedef struct {
  int16_t x, y, z;
} raw3;

static bool is_init, interrupt_on;
static TaskHandle_t task;
static QueueHandle_t acc_queue, gyro_queue, mag_queue, baro_queue;
static SemaphoreHandle_t data_ready;

/* The chips' registers, as of the latest interrupt. */
static raw3 gyro_raw, acc_raw;
static float baro_asl_m;
static uint64_t interrupt_us;

/* The driver's state. */
static raw3 ring[BIAS_SAMPLES];
static int ring_head;
static bool ring_full, bias_found;
static Axis3f bias_variance, bias_mean, bias;
static int32_t last_bias_tick;
static bool acc_scale_found;
static float acc_scale_sum, acc_scale = 1.0f;
static int acc_scale_count;
static lpf2pData gyro_lpf[3], acc_lpf[3];
static float cos_pitch = 1, sin_pitch = 0, cos_roll = 1, sin_roll = 0;
static float imu_phi, imu_theta, imu_psi; /* imu_sensors.*: deg */
static uint8_t baro_present;
static sensorData_t data;
static int baro_countdown = BARO_EVERY_TICKS;

static int16_t quantise(float value, float per_lsb) {
  const float lsb = roundf(value / per_lsb);
  if (lsb > 32767.0f) return 32767;
  if (lsb < -32768.0f) return -32768;
  return (int16_t)lsb;
}

void crazysim_fw_imu_interrupt(const crazysim_fw_input *in) {
  gyro_raw.x = quantise(in->gyro_dps[0], GYRO_DPS_PER_LSB);
  gyro_raw.y = quantise(in->gyro_dps[1], GYRO_DPS_PER_LSB);
  gyro_raw.z = quantise(in->gyro_dps[2], GYRO_DPS_PER_LSB);
  acc_raw.x = quantise(in->acc_g[0], ACC_G_PER_LSB);
  acc_raw.y = quantise(in->acc_g[1], ACC_G_PER_LSB);
  acc_raw.z = quantise(in->acc_g[2], ACC_G_PER_LSB);
  if (in->baro_fresh) baro_asl_m = in->baro_asl_m;
  if (!interrupt_on || task == NULL) return;
  interrupt_us = usecTimestamp();
  vTaskNotifyGiveFromISR(task, NULL);
}

int crazysim_fw_imu_calibrated(void) { return bias_found; }

static void ring_add(raw3 s) {
  ring[ring_head++] = s;
  if (ring_head == BIAS_SAMPLES) {
    ring_head = 0;
    ring_full = true;
  }
}

static void ring_variance_and_mean(void) {
  int64_t sum[3] = {0, 0, 0}, sum_sq[3] = {0, 0, 0};
  for (int i = 0; i < BIAS_SAMPLES; ++i) {
    const int64_t v[3] = {ring[i].x, ring[i].y, ring[i].z};
    for (int k = 0; k < 3; ++k) {
      sum[k] += v[k];
      sum_sq[k] += v[k] * v[k];
    }
  }
  float mean[3], var[3];
  for (int k = 0; k < 3; ++k) {
    mean[k] = (float)sum[k] / BIAS_SAMPLES;
    var[k] = (float)(sum_sq[k] / BIAS_SAMPLES) - mean[k] * mean[k];
  }
  bias_mean.x = mean[0], bias_mean.y = mean[1], bias_mean.z = mean[2];
  bias_variance.x = var[0], bias_variance.y = var[1], bias_variance.z = var[2];
}

static void update_bias(raw3 s) {
  ring_add(s);
  if (bias_found || !ring_full) return;
  ring_variance_and_mean();
  if (bias_variance.x < BIAS_VARIANCE_LSB2 && bias_variance.y < BIAS_VARIANCE_LSB2 &&
      bias_variance.z < BIAS_VARIANCE_LSB2 &&
      last_bias_tick + BIAS_MIN_INTERVAL_MS < (int32_t)xTaskGetTickCount()) {
    last_bias_tick = (int32_t)xTaskGetTickCount();
    bias = bias_mean;
    bias_found = true;
  }
}

static void update_acc_scale(raw3 a) {
  if (acc_scale_found) return;
  const float x = a.x * ACC_G_PER_LSB, y = a.y * ACC_G_PER_LSB, z = a.z * ACC_G_PER_LSB;
  acc_scale_sum += sqrtf(x * x + y * y + z * z);
  if (++acc_scale_count == ACC_SCALE_SAMPLES) {
    acc_scale = acc_scale_sum / ACC_SCALE_SAMPLES;
    acc_scale_found = true;
  }
}

/* imu_sensors' rotation from the IMU's axes to the airframe's (deg). */
static void to_airframe(const Axis3f *in, Axis3f *out) {
  const float d = (float)M_PI / 180;
  const float sphi = sinf(imu_phi * d), cphi = cosf(imu_phi * d);
  const float sth = sinf(imu_theta * d), cth = cosf(imu_theta * d);
  const float spsi = sinf(imu_psi * d), cpsi = cosf(imu_psi * d);
  const float r[3][3] = {
      {cth * cpsi, cth * spsi, -sth},
      {sphi * sth * cpsi - cphi * spsi, sphi * sth * spsi + cphi * cpsi, sphi * cth},
      {cphi * sth * cpsi + sphi * spsi, cphi * sth * spsi - sphi * cpsi, cphi * cth}};
  out->x = in->x * r[0][0] + in->y * r[0][1] + in->z * r[0][2];
  out->y = in->x * r[1][0] + in->y * r[1][1] + in->z * r[1][2];
  out->z = in->x * r[2][0] + in->y * r[2][1] + in->z * r[2][2];
}

/* The config block's level calibration: about x by the roll, then about y by the pitch. */
static void to_gravity(const Axis3f *in, Axis3f *out) {
  const float y1 = in->y * cos_roll - in->z * sin_roll;
  const float z1 = in->y * sin_roll + in->z * cos_roll;
  out->x = in->x * cos_pitch - z1 * sin_pitch;
  out->y = y1;
  out->z = in->x * sin_pitch + z1 * cos_pitch;
}

static void low_pass(lpf2pData *f, Axis3f *v) {
  for (int i = 0; i < 3; ++i) v->axis[i] = lpf2pApply(&f[i], v->axis[i]);
}

static void process_sample(void) {
  measurement_t m;
  data.interruptTimestamp = interrupt_us;
  update_bias(gyro_raw);
  if (bias_found) update_acc_scale(acc_raw);

  Axis3f g = {{(gyro_raw.x - bias.x) * GYRO_DPS_PER_LSB, (gyro_raw.y - bias.y) * GYRO_DPS_PER_LSB,
               (gyro_raw.z - bias.z) * GYRO_DPS_PER_LSB}};
  to_airframe(&g, &data.gyro);
  low_pass(gyro_lpf, &data.gyro);
  m.type = MeasurementTypeGyroscope;
  m.data.gyroscope.gyro = data.gyro;
  estimatorEnqueue(&m);

  Axis3f a = {{acc_raw.x * ACC_G_PER_LSB / acc_scale, acc_raw.y * ACC_G_PER_LSB / acc_scale,
               acc_raw.z * ACC_G_PER_LSB / acc_scale}};
  Axis3f framed;
  to_airframe(&a, &framed);
  to_gravity(&framed, &data.acc);
  low_pass(acc_lpf, &data.acc);
  m.type = MeasurementTypeAcceleration;
  m.data.acceleration.acc = data.acc;
  estimatorEnqueue(&m);
}

/* The BMP388's pressure for the host's altitude, read back through the driver's formula
 * (asl = ((1015.7 hPa / p)^0.190263 - 1) * 298.15 K / 0.0065 K/m), so that the firmware
 * computes the host's altitude to float rounding. */
static void read_baro(void) {
  const float p_hpa =
      1015.7f / powf(baro_asl_m * 0.0065f / (25.0f + 273.15f) + 1.0f, 1.0f / 0.1902630958f);
  data.baro.pressure = p_hpa;
  data.baro.temperature = 25.0f;
  data.baro.asl =
      ((powf((1015.7f / data.baro.pressure), 0.1902630958f) - 1.0f) * (25.0f + 273.15f)) / 0.0065f;
  measurement_t m;
  m.type = MeasurementTypeBarometer;
  m.data.barometer.baro = data.baro;
  estimatorEnqueue(&m);
}

static void sensors_task(void *arg) {
  (void)arg;
  systemWaitStart();
  for (;;) {
    if (ulTaskNotifyTake(pdTRUE, portMAX_DELAY)) process_sample();
    if (baro_present && --baro_countdown == 0) {
      read_baro();
      baro_countdown = BARO_EVERY_TICKS;
    }
    xQueueOverwrite(acc_queue, &data.acc);
    xQueueOverwrite(gyro_queue, &data.gyro);
    if (baro_present) xQueueOverwrite(baro_queue, &data.baro);
    xSemaphoreGive(data_ready);
  }
}

void sensorsBmi088Bmp3xxInit_I2C(void) {
  if (is_init) return;
  vTaskDelay(M2T(STARTUP_MS));
  baro_present = 1;
  for (int i = 0; i < 3; ++i) {
    lpf2pInit(&gyro_lpf[i], 1000, 80);
    lpf2pInit(&acc_lpf[i], 1000, 30);
  }
  const float d = (float)M_PI / 180;
  cos_pitch = cosf(configblockGetCalibPitch() * d);
  sin_pitch = sinf(configblockGetCalibPitch() * d);
  cos_roll = cosf(configblockGetCalibRoll() * d);
  sin_roll = sinf(configblockGetCalibRoll() * d);
  is_init = true;
  acc_queue = xQueueCreate(1, sizeof(Axis3f));
  gyro_queue = xQueueCreate(1, sizeof(Axis3f));
  mag_queue = xQueueCreate(1, sizeof(Axis3f));
  baro_queue = xQueueCreate(1, sizeof(baro_t));
  xTaskCreate(sensors_task, SENSORS_TASK_NAME, SENSORS_TASK_STACKSIZE, NULL, SENSORS_TASK_PRI,
              &task);
  data_ready = xSemaphoreCreateBinary();
  interrupt_on = true;
}

bool sensorsBmi088Bmp3xxTest(void) { return is_init; }
bool sensorsBmi088Bmp3xxAreCalibrated(void) { return bias_found; }
bool sensorsBmi088Bmp3xxManufacturingTest(void) { return true; }

void sensorsBmi088Bmp3xxAcquire(sensorData_t *sensors) {
  sensorsReadGyro(&sensors->gyro);
  sensorsReadAcc(&sensors->acc);
  sensorsReadMag(&sensors->mag);
  sensorsReadBaro(&sensors->baro);
  sensors->interruptTimestamp = data.interruptTimestamp;
}

void sensorsBmi088Bmp3xxWaitDataReady(void) { xSemaphoreTake(data_ready, portMAX_DELAY); }
bool sensorsBmi088Bmp3xxReadGyro(Axis3f *gyro) {
  return xQueueReceive(gyro_queue, gyro, 0) == pdTRUE;
}
bool sensorsBmi088Bmp3xxReadAcc(Axis3f *acc) { return xQueueReceive(acc_queue, acc, 0) == pdTRUE; }
bool sensorsBmi088Bmp3xxReadMag(Axis3f *mag) { return xQueueReceive(mag_queue, mag, 0) == pdTRUE; }
bool sensorsBmi088Bmp3xxReadBaro(baro_t *baro) {
  return xQueueReceive(baro_queue, baro, 0) == pdTRUE;
}

void sensorsBmi088Bmp3xxSetAccMode(accModes accMode) {
  const float cutoff = accMode == ACC_MODE_PROPTEST ? 500 : 30;
  for (int i = 0; i < 3; ++i) lpf2pInit(&acc_lpf[i], 1000, cutoff);
}

void sensorsBmi088Bmp3xxDataAvailableCallback(void) {
  interrupt_us = usecTimestamp();
  if (task != NULL) vTaskNotifyGiveFromISR(task, NULL);
}

LOG_GROUP_START(gyro)
LOG_ADD(LOG_INT16, xRaw, &gyro_raw.x)
LOG_ADD(LOG_INT16, yRaw, &gyro_raw.y)
LOG_ADD(LOG_INT16, zRaw, &gyro_raw.z)
LOG_ADD(LOG_FLOAT, xVariance, &bias_variance.x)
LOG_ADD(LOG_FLOAT, yVariance, &bias_variance.y)
LOG_ADD(LOG_FLOAT, zVariance, &bias_variance.z)
LOG_GROUP_STOP(gyro)

PARAM_GROUP_START(imu_sensors)
PARAM_ADD(PARAM_UINT8 | PARAM_RONLY, BMP3XX, &baro_present)
PARAM_ADD(PARAM_FLOAT | PARAM_PERSISTENT, imuPhi, &imu_phi)
PARAM_ADD(PARAM_FLOAT | PARAM_PERSISTENT, imuTheta, &imu_theta)
PARAM_ADD(PARAM_FLOAT | PARAM_PERSISTENT, imuPsi, &imu_psi)
PARAM_GROUP_STOP(imu_sensors)
