/* The simulation platform layer's sources (firmware/sdk/platform/src) on their own: the
 * CMSIS-DSP functions against hand-computed results, the kernel objects' semantics, the
 * heap's accounting, and a placeholder's message and SIGABRT. A plain C program: exit 0
 * when every check holds (CTest firmware.platform). */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "FreeRTOS.h"
#include "arm_math.h"
#include "event_groups.h"
#include "fw_sched.h"
#include "queue.h"
#include "semphr.h"
#include "timers.h"

static int failures;
#define CHECK(cond)                                                      \
  do {                                                                   \
    if (!(cond)) {                                                       \
      fprintf(stderr, "%s:%d: failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                        \
    }                                                                    \
  } while (0)
#define NEAR(a, b) (fabsf((a) - (b)) < 1e-5f)

void motorsInit(void); /* a placeholder (fw_placeholders.c): never returns */

static void dsp(void) {
  float a[6] = {1, 2, 3, 4, 5, 6};    /* 2 x 3 */
  float b[6] = {7, 8, 9, 10, 11, 12}; /* 3 x 2 */
  float c[4], t[6];
  arm_matrix_instance_f32 A = {2, 3, a}, B = {3, 2, b}, C = {2, 2, c}, T = {3, 2, t};
  CHECK(arm_mat_mult_f32(&A, &B, &C) == ARM_MATH_SUCCESS);
  CHECK(c[0] == 58 && c[1] == 64 && c[2] == 139 && c[3] == 154);
  CHECK(arm_mat_mult_f32(&A, &A, &C) == ARM_MATH_SIZE_MISMATCH);
  CHECK(arm_mat_trans_f32(&A, &T) == ARM_MATH_SUCCESS);
  CHECK(t[0] == 1 && t[1] == 4 && t[2] == 2 && t[3] == 5 && t[4] == 3 && t[5] == 6);
  CHECK(arm_mat_trans_f32(&A, &A) == ARM_MATH_SIZE_MISMATCH);

  /* A pivot is needed (a zero on the diagonal); the inverse of [[0 2 0][1 0 0][0 0 4]]. */
  float m[9] = {0, 2, 0, 1, 0, 0, 0, 0, 4}, inv[9];
  arm_matrix_instance_f32 M = {3, 3, m}, I = {3, 3, inv};
  CHECK(arm_mat_inverse_f32(&M, &I) == ARM_MATH_SUCCESS);
  const float want[9] = {0, 1, 0, 0.5f, 0, 0, 0, 0, 0.25f};
  for (int i = 0; i < 9; ++i) CHECK(NEAR(inv[i], want[i]));
  float s[4] = {1, 2, 2, 4}, sinv[4];
  arm_matrix_instance_f32 S = {2, 2, s}, SI = {2, 2, sinv};
  CHECK(arm_mat_inverse_f32(&S, &SI) == ARM_MATH_SINGULAR);

  float sum[2], scaled[2], dot = 0;
  arm_mat_scale_f32(&(arm_matrix_instance_f32){1, 2, a}, 2.0f,
                    &(arm_matrix_instance_f32){1, 2, scaled});
  CHECK(scaled[0] == 2 && scaled[1] == 4);
  arm_add_f32(a, b, sum, 2);
  CHECK(sum[0] == 8 && sum[1] == 10);
  arm_sub_f32(b, a, sum, 2);
  CHECK(sum[0] == 6 && sum[1] == 6);
  arm_scale_f32(a, 0.5f, scaled, 2);
  CHECK(scaled[0] == 0.5f && scaled[1] == 1.0f);
  arm_dot_prod_f32(a, b, 3, &dot);
  CHECK(dot == 7 + 16 + 27);
}

static void kernel(void) {
  const size_t free0 = xPortGetFreeHeapSize();
  QueueHandle_t q = xQueueCreate(2, sizeof(int));
  CHECK(q != NULL && xPortGetFreeHeapSize() < free0);
  int v = 1, out = 0;
  CHECK(xQueueReceive(q, &out, 0) == pdFALSE);
  CHECK(xQueueSend(q, &v, 0) == pdPASS);
  v = 2;
  CHECK(xQueueSendToFront(q, &v, 0) == pdPASS);
  CHECK(xQueueSend(q, &v, 0) == errQUEUE_FULL && uxQueueMessagesWaiting(q) == 2);
  CHECK(xQueuePeek(q, &out, 0) == pdPASS && out == 2 && uxQueueMessagesWaiting(q) == 2);
  CHECK(xQueueReceive(q, &out, 0) == pdPASS && out == 2);
  CHECK(xQueueReceive(q, &out, 0) == pdPASS && out == 1);
  vQueueDelete(q);
  CHECK(xPortGetFreeHeapSize() == free0);

  QueueHandle_t one = xQueueCreate(1, sizeof(int));
  v = 5;
  xQueueOverwrite(one, &v);
  v = 6;
  xQueueOverwrite(one, &v);
  CHECK(uxQueueMessagesWaiting(one) == 1 && xQueueReceive(one, &out, 0) == pdPASS && out == 6);

  SemaphoreHandle_t bin = xSemaphoreCreateBinary(), mutex = xSemaphoreCreateMutex();
  CHECK(xSemaphoreTake(bin, 0) == pdFALSE);
  CHECK(xSemaphoreGive(bin) == pdPASS && xSemaphoreGive(bin) == pdFALSE);
  CHECK(xSemaphoreTake(bin, 0) == pdPASS);
  CHECK(xSemaphoreTake(mutex, 0) == pdPASS && xSemaphoreTake(mutex, 0) == pdFALSE);
  CHECK(xSemaphoreGive(mutex) == pdPASS);

  EventGroupHandle_t g = xEventGroupCreate();
  xEventGroupSetBits(g, 0x5);
  CHECK(xEventGroupWaitBits(g, 0x4, pdTRUE, pdTRUE, 0) == 0x5 && xEventGroupGetBits(g) == 0x1);
  CHECK(xEventGroupClearBits(g, 0x1) == 0x1 && xEventGroupGetBits(g) == 0);

  int id = 7;
  TimerHandle_t t = xTimerCreate("t", 10, pdTRUE, &id, NULL);
  CHECK(t != NULL && pvTimerGetTimerID(t) == &id && xTimerIsTimerActive(t) == pdFALSE);
  CHECK(xTimerStart(t, 0) == pdPASS && xTimerIsTimerActive(t) == pdTRUE);
  CHECK(xTimerStop(t, 0) == pdPASS && xTimerIsTimerActive(t) == pdFALSE);
  CHECK(xTimerCreate("zero", 0, pdTRUE, NULL, NULL) == NULL);

  CHECK(pvPortMalloc((size_t)configTOTAL_HEAP_SIZE + 1) == NULL);
  CHECK(xTaskGetTickCount() == 0);
}

/* The scheduler on simulated time (fw_sched.c): priorities, blocking with and without
 * timeouts, preemption by a give, delays, notifications, a timer's callback. */
static QueueHandle_t sched_queue;
static SemaphoreHandle_t sched_sem;
static char trace[64];
static int trace_len;
static TickType_t got_at, timed_out_at;
static int timer_fired_at[4], timer_fires;
static void mark(char c) {
  if (trace_len < (int)sizeof trace - 1) trace[trace_len++] = c;
}
static void consumer(void *arg) {
  (void)arg;
  int v = 0;
  mark('c'); /* higher priority: runs first */
  if (xQueueReceive(sched_queue, &v, portMAX_DELAY) == pdPASS && v == 42)
    got_at = xTaskGetTickCount();
  mark('C');
  if (xSemaphoreTake(sched_sem, 5) == pdFALSE) timed_out_at = xTaskGetTickCount();
  if (xSemaphoreTake(sched_sem, portMAX_DELAY) == pdTRUE) mark('S');
  for (;;) vTaskDelay(portMAX_DELAY);
}
static void producer(void *arg) {
  (void)arg;
  const int v = 42;
  mark('p');
  vTaskDelay(3);
  xQueueSend(sched_queue, &v, 0); /* wakes the consumer, which preempts at once */
  mark('P');
  vTaskDelay(10);
  xSemaphoreGive(sched_sem);
  mark('G');
  for (;;) vTaskDelay(portMAX_DELAY);
}
static void on_timer(TimerHandle_t t) {
  (void)t;
  if (timer_fires < 4) timer_fired_at[timer_fires] = (int)xTaskGetTickCount();
  ++timer_fires;
}
static void scheduler(void) {
  sched_queue = xQueueCreate(2, sizeof(int));
  sched_sem = xSemaphoreCreateBinary();
  xTaskCreate(producer, "prod", 200, NULL, 1, NULL);
  xTaskCreate(consumer, "cons", 200, NULL, 2, NULL);
  vTaskStartScheduler();
  TimerHandle_t tm = xTimerCreate("tm", 7, pdTRUE, NULL, on_timer);
  xTimerStart(tm, 0);
  crazysim_fw_sched_run();
  for (int i = 0; i < 30; ++i) {
    crazysim_fw_sched_tick();
    crazysim_fw_sched_run();
  }
  trace[trace_len] = '\0';
  CHECK(strcmp(trace, "cpCPSG") == 0);
  CHECK(got_at == 3);
  CHECK(timed_out_at == 8);
  CHECK(timer_fires == 4 && timer_fired_at[0] == 7 && timer_fired_at[1] == 14 &&
        timer_fired_at[3] == 28);
  CHECK(uxTaskGetNumberOfTasks() == 3); /* the two and the timer service */
  CHECK(xTaskGetTickCount() == 30);
}

/* A placeholder prints its name and stops with SIGABRT. */
static void expect_abort(void (*call)(void), const char *message) {
  int fds[2];
  if (pipe(fds) != 0) {
    ++failures;
    return;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 2);
    call();
    _exit(0);
  }
  close(fds[1]);
  char buf[256] = {0};
  ssize_t n = read(fds[0], buf, sizeof buf - 1);
  (void)n;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT);
  if (strstr(buf, message) == NULL) {
    fprintf(stderr, "expected \"%s\", got \"%s\"\n", message, buf);
    ++failures;
  }
}

void uart1Init(void);

int main(void) {
  dsp();
  kernel();
  scheduler();
  expect_abort(uart1Init, "crazysim platform: uart1Init is not simulated yet\n");
  if (failures == 0) printf("platform layer: all checks hold\n");
  return failures == 0 ? 0 : 1;
}
