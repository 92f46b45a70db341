/* The simulated FreeRTOS scheduler (fw_sched.h says what it does on simulated time):
 * tasks, delays, yielding, notifications, the timer service task, the idle hook and the
 * system state. Written for crazysim from FreeRTOS's documented behaviour; no FreeRTOS
 * code. The context switch is a few lines of x86-64 assembly (callee-saved registers,
 * the stack pointer, the SSE and x87 control words): no system call per switch, which
 * matters at several switches per drone and tick. Other hosts use ucontext. */
#include "fw_sched.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "crazysim_fw_platform.h"

#if !defined(__x86_64__)
#include <ucontext.h>
#endif

/* AddressSanitizer is told of every switch between the host's stack and a task's, when
 * this file is built with it (the firmware_platform_test of a sanitizer build; crazysim
 * builds a checkout's firmware with the release's own flags, uninstrumented:
 * docs/testing.md). */
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#define FIBER_START(save, bottom, size) __sanitizer_start_switch_fiber(save, bottom, size)
#define FIBER_FINISH(save, bottom, size) __sanitizer_finish_switch_fiber(save, bottom, size)
#else
#define FIBER_START(save, bottom, size) ((void)(save), (void)(bottom), (void)(size))
#define FIBER_FINISH(save, bottom, size) ((void)(save), (void)(bottom), (void)(size))
#endif

void *__libc_malloc(size_t size);
void *__libc_realloc(void *ptr, size_t size);
void __libc_free(void *ptr);

/* --- the context switch ------------------------------------------------------------- */

#if defined(__x86_64__)
typedef struct {
  void *sp;
} fw_context;
/* Saves the caller's callee-saved state on its stack, stores the stack pointer in *from,
 * switches to `to` and restores what was saved there. */
void crazysim_fw_switch(void **from, void *to);
__asm__(
    ".text\n"
    ".globl crazysim_fw_switch\n"
    ".hidden crazysim_fw_switch\n"
    ".type crazysim_fw_switch,@function\n"
    "crazysim_fw_switch:\n"
    "  pushq %rbp\n"
    "  pushq %rbx\n"
    "  pushq %r12\n"
    "  pushq %r13\n"
    "  pushq %r14\n"
    "  pushq %r15\n"
    "  subq $8, %rsp\n"
    "  stmxcsr (%rsp)\n"
    "  fnstcw 4(%rsp)\n"
    "  movq %rsp, (%rdi)\n"
    "  movq %rsi, %rsp\n"
    "  ldmxcsr (%rsp)\n"
    "  fldcw 4(%rsp)\n"
    "  addq $8, %rsp\n"
    "  popq %r15\n"
    "  popq %r14\n"
    "  popq %r13\n"
    "  popq %r12\n"
    "  popq %rbx\n"
    "  popq %rbp\n"
    "  ret\n"
    ".size crazysim_fw_switch, .-crazysim_fw_switch\n");
#else
typedef struct {
  ucontext_t uc;
} fw_context;
#endif

/* --- tasks -------------------------------------------------------------------------- */

enum { TASK_READY, TASK_BLOCKED, TASK_SUSPENDED, TASK_DELETED };

typedef struct fw_task {
  char name[configMAX_TASK_NAME_LEN];
  TaskFunction_t fn;
  void *arg;
  UBaseType_t priority;
  UBaseType_t number;
  fw_context context;
  unsigned char *map; /* the guard page, then the stack */
  size_t map_bytes;
  uint32_t depth_words; /* as created (the ARM stack's size) */
  int state;
  const void *wait_on;
  int timed;
  TickType_t wake;
  int woken;
  uint64_t order; /* FIFO among the ready tasks of a priority */
  int ready_slot; /* its place in `ready` while its state is TASK_READY */
  TaskHookFunction_t tag;
  uint32_t notify_value;
  int notify_pending;
  void *fake_stack; /* its AddressSanitizer state while switched out */
} fw_task;

static fw_task **tasks;
static int task_count, task_capacity;
/* The tasks whose state is TASK_READY (the running one too), in no order: pick() chooses
 * among them by priority and FIFO order, so it looks at the few ready tasks rather than at
 * all of them. Its capacity is task_capacity. Every state change goes through set_state. */
static fw_task **ready;
static int ready_count;
static UBaseType_t task_numbers;
static fw_task *current;
static fw_context host;
static void *host_fake_stack; /* the host's stack, as AddressSanitizer is told */
static const void *host_bottom;
static size_t host_size;
static uint64_t order_seq;
static TickType_t tick_count;
static int scheduler_started;
static fw_task *timer_task;
static int deleted_pending; /* a task was deleted and its stack is not given back yet */

static void set_state(fw_task *t, int state) {
  if (t->state == state) return;
  if (t->state == TASK_READY) {
    fw_task *last = ready[--ready_count];
    ready[t->ready_slot] = last;
    last->ready_slot = t->ready_slot;
  }
  if (state == TASK_READY) {
    t->ready_slot = ready_count;
    ready[ready_count++] = t;
  }
  t->state = state;
}
static const char timer_service_object = 0;

/* The page size, asked once (sysconf is a library call: the scheduler's loop needs it for
 * every switch). */
static size_t page_size(void) {
  static size_t page;
  if (page == 0) page = (size_t)sysconf(_SC_PAGESIZE);
  return page;
}

/* Bytes of simulated stack per task: x86-64 code needs more than the ARM's words (64-bit
 * pointers and registers spilled), so at least 64 KiB and eight times the ARM's bytes. Only
 * the pages a task touches cost memory. */
static size_t stack_bytes_for(uint32_t depth_words) {
  size_t bytes = (size_t)depth_words * sizeof(StackType_t) * 8;
  if (bytes < 64 * 1024) bytes = 64 * 1024;
  const size_t page = page_size();
  return (bytes + page - 1) / page * page;
}

TickType_t xTaskGetTickCount(void) { return tick_count; }
TickType_t xTaskGetTickCountFromISR(void) { return tick_count; }

int crazysim_fw_sched_in_task(void) { return current != NULL; }

static void switch_to_host(void) {
  fw_task *t = current;
  /* A deleted task never runs again: its sanitizer state goes with this switch. */
  FIBER_START(t->state == TASK_DELETED ? NULL : &t->fake_stack, host_bottom, host_size);
#if defined(__x86_64__)
  crazysim_fw_switch(&t->context.sp, host.sp);
#else
  swapcontext(&t->context.uc, &host.uc);
#endif
  FIBER_FINISH(t->fake_stack, &host_bottom, &host_size);
}

static void task_entry(void) {
  FIBER_FINISH(NULL, &host_bottom, &host_size);
  fw_task *t = current;
  t->fn(t->arg);
  /* A FreeRTOS task must not return; the real port traps it. Here it ends the task. */
  set_state(t, TASK_DELETED);
  deleted_pending = 1;
  switch_to_host();
  for (;;) {
  }
}

static void make_context(fw_task *t) {
  const size_t page = page_size();
  /* Each task's stack starts a different number of cache lines below its page-aligned
   * end: every top at the same page offset would put the hottest line of every task of
   * every drone in the same cache sets, which thrash (the tasks take turns every tick). */
  unsigned char *top = t->map + t->map_bytes - (size_t)((t->number * 7) % 61) * 64;
#if defined(__x86_64__)
  uint64_t *sp = (uint64_t *)top;
  *--sp = 0;                               /* task_entry's return address: none */
  *--sp = (uint64_t)(uintptr_t)task_entry; /* where the first switch returns to */
  for (int i = 0; i < 6; ++i) *--sp = 0;   /* rbp, rbx, r12..r15 */
  --sp;
  uint32_t mxcsr;
  uint16_t fpucw;
  __asm__ volatile("stmxcsr %0" : "=m"(mxcsr));
  __asm__ volatile("fnstcw %0" : "=m"(fpucw));
  memcpy(sp, &mxcsr, 4);
  memcpy((char *)sp + 4, &fpucw, 2);
  t->context.sp = sp;
#else
  getcontext(&t->context.uc);
  t->context.uc.uc_stack.ss_sp = t->map + page;
  t->context.uc.uc_stack.ss_size = t->map_bytes - page;
  t->context.uc.uc_link = NULL;
  makecontext(&t->context.uc, task_entry, 0);
#endif
  (void)page;
}

static fw_task *task_new(TaskFunction_t fn, const char *name, uint32_t depth, void *arg,
                         UBaseType_t priority) {
  if (task_count == task_capacity) {
    const int cap = task_capacity ? task_capacity * 2 : 32;
    fw_task **grown = __libc_realloc(tasks, (size_t)cap * sizeof *grown);
    if (grown == NULL) return NULL;
    tasks = grown;
    fw_task **grown_ready = __libc_realloc(ready, (size_t)cap * sizeof *grown_ready);
    if (grown_ready == NULL) return NULL;
    ready = grown_ready;
    task_capacity = cap;
  }
  fw_task *t = __libc_malloc(sizeof *t);
  if (t == NULL) return NULL;
  memset(t, 0, sizeof *t);
  const size_t page = page_size();
  t->map_bytes = page + stack_bytes_for(depth);
  t->map = mmap(NULL, t->map_bytes, PROT_READ | PROT_WRITE,
                MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_STACK, -1, 0);
  if (t->map == MAP_FAILED) {
    __libc_free(t);
    return NULL;
  }
  mprotect(t->map, page, PROT_NONE); /* an overflow faults instead of corrupting */
  if (name != NULL) {
    strncpy(t->name, name, sizeof t->name - 1);
  }
  t->fn = fn;
  t->arg = arg;
  t->priority = priority < configMAX_PRIORITIES ? priority : configMAX_PRIORITIES - 1;
  t->depth_words = depth;
  t->number = ++task_numbers;
  t->state = TASK_SUSPENDED; /* not in `ready` yet (a zeroed task reads as ready) */
  set_state(t, TASK_READY);
  t->order = ++order_seq;
  make_context(t);
  tasks[task_count++] = t;
  return t;
}

static void task_free(fw_task *t) {
  munmap(t->map, t->map_bytes);
  __libc_free(t);
}

/* Removes deleted tasks that are not running (their stacks are no longer in use). */
static void reap(void) {
  if (!deleted_pending) return;
  deleted_pending = 0;
  int j = 0;
  for (int i = 0; i < task_count; ++i) {
    fw_task *t = tasks[i];
    if (t->state == TASK_DELETED && t != current) {
      task_free(t);
    } else {
      if (t->state == TASK_DELETED) deleted_pending = 1; /* the running one, next time */
      tasks[j++] = t;
    }
  }
  task_count = j;
}

static fw_task *pick(void) {
  fw_task *best = NULL;
  for (int i = 0; i < ready_count; ++i) {
    fw_task *t = ready[i];
    if (best == NULL || t->priority > best->priority ||
        (t->priority == best->priority && t->order < best->order))
      best = t;
  }
  return best;
}

void crazysim_fw_sched_run(void) {
  fw_task *t;
  while ((t = pick()) != NULL) {
    current = t;
    const size_t page = page_size();
    FIBER_START(&host_fake_stack, t->map + page, t->map_bytes - page);
#if defined(__x86_64__)
    crazysim_fw_switch(&host.sp, t->context.sp);
#else
    swapcontext(&host.uc, &t->context.uc);
#endif
    FIBER_FINISH(host_fake_stack, NULL, NULL);
    current = NULL;
    reap();
  }
}

static int expired(const fw_task *t) { return t->timed && (int32_t)(tick_count - t->wake) >= 0; }

void crazysim_fw_sched_tick(void) {
  ++tick_count;
  for (int i = 0; i < task_count; ++i) {
    fw_task *t = tasks[i];
    if (t->state == TASK_BLOCKED && expired(t)) {
      set_state(t, TASK_READY);
      t->woken = 0;
      t->order = ++order_seq;
    }
  }
}

int crazysim_fw_sched_block(const void *object, TickType_t ticks) {
  if (current == NULL || ticks == 0) return 0;
  fw_task *t = current;
  set_state(t, TASK_BLOCKED);
  t->wait_on = object;
  t->woken = 0;
  t->timed = ticks != portMAX_DELAY;
  t->wake = tick_count + ticks;
  switch_to_host();
  t->wait_on = NULL;
  return t->woken;
}

/* Wakes `t` if it waits on `object` (a wake that can only concern one task: its own
 * notification, the timer service's changes); what crazysim_fw_sched_wake does for it. */
static void wake_task(fw_task *t, const void *object) {
  if (t == NULL || t->state != TASK_BLOCKED || t->wait_on != object || object == NULL) return;
  set_state(t, TASK_READY);
  t->woken = 1;
  t->order = ++order_seq;
  if (current != NULL && t->priority > current->priority) switch_to_host();
}

void crazysim_fw_sched_wake(const void *object) {
  int preempt = 0;
  for (int i = 0; i < task_count; ++i) {
    fw_task *t = tasks[i];
    if (t->state != TASK_BLOCKED || t->wait_on != object || object == NULL) continue;
    set_state(t, TASK_READY);
    t->woken = 1;
    t->order = ++order_seq;
    if (current != NULL && t->priority > current->priority) preempt = 1;
  }
  if (preempt) switch_to_host(); /* current stays ready, first of its priority */
}

TickType_t crazysim_fw_sched_remaining(TickType_t start, TickType_t ticks) {
  if (ticks == portMAX_DELAY) return portMAX_DELAY;
  const TickType_t spent = tick_count - start;
  return spent >= ticks ? 0 : ticks - spent;
}

/* Every task's stack given back (the host unloads the module next). Called by the host,
 * never from a task; after a fault the faulted task is still `current` (the host's guard
 * left its stack): it is abandoned with the others. */
void crazysim_fw_release(void) {
  current = NULL;
  for (int i = 0; i < task_count; ++i) task_free(tasks[i]);
  task_count = 0;
  __libc_free(tasks);
  tasks = NULL;
  __libc_free(ready);
  ready = NULL;
  ready_count = 0;
  task_capacity = 0;
}

const char *crazysim_fw_sched_stack_owner(uintptr_t address) {
  const uintptr_t page = (uintptr_t)page_size();
  for (int i = 0; i < task_count; ++i) {
    const uintptr_t base = (uintptr_t)tasks[i]->map;
    if (address >= base && address < base + page) return tasks[i]->name;
  }
  return NULL;
}

/* --- the task API ------------------------------------------------------------------- */

BaseType_t xTaskCreate(TaskFunction_t pxTaskCode, const char *const pcName,
                       const uint32_t usStackDepth, void *const pvParameters,
                       UBaseType_t uxPriority, TaskHandle_t *const pxCreatedTask) {
  fw_task *t = task_new(pxTaskCode, pcName, usStackDepth, pvParameters, uxPriority);
  if (t == NULL) return pdFAIL; /* errCOULD_NOT_ALLOCATE_REQUIRED_MEMORY is -1 */
  if (pxCreatedTask != NULL) *pxCreatedTask = t;
  if (current != NULL && t->priority > current->priority) switch_to_host(); /* preempted */
  return pdPASS;
}

TaskHandle_t xTaskCreateStatic(TaskFunction_t pxTaskCode, const char *const pcName,
                               const uint32_t ulStackDepth, void *const pvParameters,
                               UBaseType_t uxPriority, StackType_t *const puxStackBuffer,
                               StaticTask_t *const pxTaskBuffer) {
  (void)puxStackBuffer;
  (void)pxTaskBuffer;
  TaskHandle_t handle = NULL;
  if (xTaskCreate(pxTaskCode, pcName, ulStackDepth, pvParameters, uxPriority, &handle) != pdPASS)
    return NULL;
  return handle;
}

static fw_task *task_of(TaskHandle_t handle) {
  return handle != NULL ? (fw_task *)handle : current;
}

void vTaskDelete(TaskHandle_t xTaskToDelete) {
  fw_task *t = task_of(xTaskToDelete);
  if (t == NULL) return;
  set_state(t, TASK_DELETED);
  deleted_pending = 1;
  if (t == current) {
    switch_to_host();
  } else {
    reap();
  }
}

void vTaskDelay(const TickType_t xTicksToDelay) {
  if (current == NULL) return;
  if (xTicksToDelay == 0) {
    crazysim_fw_yield();
    return;
  }
  crazysim_fw_sched_block(NULL, xTicksToDelay);
}

/* Wakes at *previous + increment, unless that time is not ahead of the tick any more (the
 * task fell behind): then it does not wait. Both comparisons are modulo the tick's wrap. */
BaseType_t xTaskDelayUntil(TickType_t *const pxPreviousWakeTime, const TickType_t xTimeIncrement) {
  const TickType_t previous = *pxPreviousWakeTime;
  const TickType_t wake = previous + xTimeIncrement;
  int should_wait;
  if (tick_count < previous) {
    should_wait = wake < previous && wake > tick_count;
  } else {
    should_wait = wake < previous || wake > tick_count;
  }
  *pxPreviousWakeTime = wake;
  if (should_wait && current != NULL) {
    crazysim_fw_sched_block(NULL, wake - tick_count);
  } else {
    crazysim_fw_yield();
  }
  return should_wait ? pdTRUE : pdFALSE;
}

void vTaskDelayUntil(TickType_t *const pxPreviousWakeTime, const TickType_t xTimeIncrement) {
  (void)xTaskDelayUntil(pxPreviousWakeTime, xTimeIncrement);
}

void crazysim_fw_yield(void) {
  if (current == NULL) return;
  current->order = ++order_seq;
  switch_to_host();
}

void vTaskYield(void) { crazysim_fw_yield(); }

TaskHandle_t xTaskGetCurrentTaskHandle(void) { return current; }

char *pcTaskGetName(TaskHandle_t xTaskToQuery) {
  fw_task *t = task_of(xTaskToQuery);
  return t != NULL ? t->name : NULL;
}

TaskHandle_t xTaskGetHandle(const char *pcNameToQuery) {
  for (int i = 0; i < task_count; ++i)
    if (tasks[i]->state != TASK_DELETED && strcmp(tasks[i]->name, pcNameToQuery) == 0)
      return tasks[i];
  return NULL;
}

/* The simulated stack's words never used: untouched pages read zero, so the lowest word
 * that is not zero marks the deepest the task has been (a frame that wrote only zeros at
 * its deepest is missed, as FreeRTOS's check misses one that wrote its fill pattern). */
static size_t stack_unused_bytes(const fw_task *t) {
  const size_t page = page_size();
  const uint64_t *w = (const uint64_t *)(t->map + page);
  const size_t words = (t->map_bytes - page) / sizeof *w;
  size_t i = 0;
  while (i < words && w[i] == 0) ++i;
  return i * sizeof *w;
}

UBaseType_t uxTaskGetStackHighWaterMark(TaskHandle_t xTask) {
  fw_task *t = task_of(xTask);
  return t != NULL ? (UBaseType_t)(stack_unused_bytes(t) / sizeof(StackType_t)) : 0;
}

void vTaskSetApplicationTaskTag(TaskHandle_t xTask, TaskHookFunction_t pxHookFunction) {
  fw_task *t = task_of(xTask);
  if (t != NULL) t->tag = pxHookFunction;
}

TaskHookFunction_t xTaskGetApplicationTaskTag(TaskHandle_t xTask) {
  fw_task *t = task_of(xTask);
  return t != NULL ? t->tag : NULL;
}

UBaseType_t uxTaskPriorityGet(const TaskHandle_t xTask) {
  fw_task *t = task_of(xTask);
  return t != NULL ? t->priority : 0;
}

void vTaskPrioritySet(TaskHandle_t xTask, UBaseType_t uxNewPriority) {
  fw_task *t = task_of(xTask);
  if (t == NULL) return;
  t->priority = uxNewPriority < configMAX_PRIORITIES ? uxNewPriority : configMAX_PRIORITIES - 1;
  if (current != NULL) {
    fw_task *next = pick();
    if (next != NULL && next != current && next->priority > current->priority) switch_to_host();
  }
}

void vTaskSuspend(TaskHandle_t xTaskToSuspend) {
  fw_task *t = task_of(xTaskToSuspend);
  if (t == NULL) return;
  set_state(t, TASK_SUSPENDED);
  if (t == current) switch_to_host();
}

void vTaskResume(TaskHandle_t xTaskToResume) {
  fw_task *t = (fw_task *)xTaskToResume;
  if (t == NULL || t->state != TASK_SUSPENDED) return;
  set_state(t, TASK_READY);
  t->order = ++order_seq;
  if (current != NULL && t->priority > current->priority) switch_to_host();
}

BaseType_t xTaskResumeFromISR(TaskHandle_t xTaskToResume) {
  fw_task *t = (fw_task *)xTaskToResume;
  if (t == NULL || t->state != TASK_SUSPENDED) return pdFALSE;
  set_state(t, TASK_READY);
  t->order = ++order_seq;
  return pdTRUE;
}

BaseType_t xTaskAbortDelay(TaskHandle_t xTask) {
  fw_task *t = (fw_task *)xTask;
  if (t == NULL || t->state != TASK_BLOCKED) return pdFAIL;
  set_state(t, TASK_READY);
  t->woken = 0;
  t->order = ++order_seq;
  return pdPASS;
}

eTaskState eTaskGetState(TaskHandle_t xTask) {
  const fw_task *t = (const fw_task *)xTask;
  if (t == NULL) return eInvalid;
  if (t == current) return eRunning;
  switch (t->state) {
    case TASK_READY:
      return eReady;
    case TASK_BLOCKED:
      return eBlocked;
    case TASK_SUSPENDED:
      return eSuspended;
    default:
      return eDeleted;
  }
}

TaskHandle_t xTaskGetIdleTaskHandle(void) { return NULL; }
void vTaskSuspendAll(void) {}
BaseType_t xTaskResumeAll(void) { return pdFALSE; }
BaseType_t xTaskGetSchedulerState(void) {
  return scheduler_started ? taskSCHEDULER_RUNNING : taskSCHEDULER_NOT_STARTED;
}

UBaseType_t uxTaskGetNumberOfTasks(void) {
  UBaseType_t n = 0;
  for (int i = 0; i < task_count; ++i) n += tasks[i]->state != TASK_DELETED;
  return n;
}

UBaseType_t uxTaskGetSystemState(TaskStatus_t *const pxTaskStatusArray,
                                 const UBaseType_t uxArraySize, uint32_t *const pulTotalRunTime) {
  UBaseType_t n = 0;
  for (int i = 0; i < task_count && n < uxArraySize; ++i) {
    fw_task *t = tasks[i];
    if (t->state == TASK_DELETED) continue;
    TaskStatus_t *s = &pxTaskStatusArray[n++];
    memset(s, 0, sizeof *s);
    s->xHandle = t;
    s->pcTaskName = t->name;
    s->xTaskNumber = t->number;
    s->eCurrentState = eTaskGetState(t);
    s->uxCurrentPriority = t->priority;
    s->uxBasePriority = t->priority;
    s->ulRunTimeCounter = 0; /* run time is not simulated: code takes no simulated time */
    s->pxStackBase = (StackType_t *)(void *)(t->map + page_size());
    s->usStackHighWaterMark = (configSTACK_DEPTH_TYPE)uxTaskGetStackHighWaterMark(t);
  }
  if (pulTotalRunTime != NULL) *pulTotalRunTime = 0;
  return n;
}

void vTaskList(char *pcWriteBuffer) {
  char *p = pcWriteBuffer;
  for (int i = 0; i < task_count; ++i) {
    const fw_task *t = tasks[i];
    if (t->state == TASK_DELETED) continue;
    static const char states[] = "RBSD";
    p += sprintf(p, "%s\t%c\t%u\t%u\t%u\r\n", t->name, states[t->state], (unsigned)t->priority,
                 (unsigned)uxTaskGetStackHighWaterMark((TaskHandle_t)t), (unsigned)t->number);
  }
  *p = '\0';
}

/* --- notifications (index 0) -------------------------------------------------------- */

BaseType_t xTaskGenericNotify(TaskHandle_t xTaskToNotify, uint32_t ulValue, eNotifyAction eAction,
                              uint32_t *pulPreviousNotificationValue) {
  fw_task *t = (fw_task *)xTaskToNotify;
  if (t == NULL) return pdFAIL;
  if (pulPreviousNotificationValue != NULL) *pulPreviousNotificationValue = t->notify_value;
  const int was_pending = t->notify_pending;
  switch (eAction) {
    case eSetBits:
      t->notify_value |= ulValue;
      break;
    case eIncrement:
      ++t->notify_value;
      break;
    case eSetValueWithOverwrite:
      t->notify_value = ulValue;
      break;
    case eSetValueWithoutOverwrite:
      if (was_pending) return pdFAIL;
      t->notify_value = ulValue;
      break;
    default:
      break;
  }
  t->notify_pending = 1;
  wake_task(t, &t->notify_value); /* only t blocks on its own notification */
  return pdPASS;
}

BaseType_t xTaskGenericNotifyFromISR(TaskHandle_t xTaskToNotify, uint32_t ulValue,
                                     eNotifyAction eAction, uint32_t *pulPreviousNotificationValue,
                                     BaseType_t *pxHigherPriorityTaskWoken) {
  if (pxHigherPriorityTaskWoken != NULL) *pxHigherPriorityTaskWoken = pdFALSE;
  return xTaskGenericNotify(xTaskToNotify, ulValue, eAction, pulPreviousNotificationValue);
}

void vTaskNotifyGiveFromISR(TaskHandle_t xTaskToNotify, BaseType_t *pxHigherPriorityTaskWoken) {
  (void)xTaskGenericNotifyFromISR(xTaskToNotify, 0, eIncrement, NULL, pxHigherPriorityTaskWoken);
}

uint32_t ulTaskNotifyTake(BaseType_t xClearCountOnExit, TickType_t xTicksToWait) {
  fw_task *t = current;
  if (t == NULL) return 0;
  const TickType_t start = tick_count;
  while (t->notify_value == 0) {
    const TickType_t left = crazysim_fw_sched_remaining(start, xTicksToWait);
    if (left == 0 || !crazysim_fw_sched_block(&t->notify_value, left)) break;
  }
  const uint32_t value = t->notify_value;
  if (value != 0) t->notify_value = xClearCountOnExit ? 0 : value - 1;
  t->notify_pending = 0;
  return value;
}

BaseType_t xTaskNotifyWait(uint32_t ulBitsToClearOnEntry, uint32_t ulBitsToClearOnExit,
                           uint32_t *pulNotificationValue, TickType_t xTicksToWait) {
  fw_task *t = current;
  if (t == NULL) return pdFALSE;
  if (!t->notify_pending) {
    t->notify_value &= ~ulBitsToClearOnEntry;
    const TickType_t start = tick_count;
    while (!t->notify_pending) {
      const TickType_t left = crazysim_fw_sched_remaining(start, xTicksToWait);
      if (left == 0 || !crazysim_fw_sched_block(&t->notify_value, left)) break;
    }
  }
  if (pulNotificationValue != NULL) *pulNotificationValue = t->notify_value;
  if (!t->notify_pending) return pdFALSE;
  t->notify_value &= ~ulBitsToClearOnExit;
  t->notify_pending = 0;
  return pdTRUE;
}

BaseType_t xTaskNotifyStateClear(TaskHandle_t xTask) {
  fw_task *t = task_of(xTask);
  if (t == NULL || !t->notify_pending) return pdFALSE;
  t->notify_pending = 0;
  return pdTRUE;
}

uint32_t ulTaskNotifyValueClear(TaskHandle_t xTask, uint32_t ulBitsToClear) {
  fw_task *t = task_of(xTask);
  if (t == NULL) return 0;
  const uint32_t before = t->notify_value;
  t->notify_value &= ~ulBitsToClear;
  return before;
}

/* --- the scheduler's own tasks ------------------------------------------------------ */

/* The timer service ("Tmr Svc", configTIMER_TASK_PRIORITY): runs the callbacks of due
 * timers and pended function calls, then sleeps until the next expiry or a change. */
static void timer_service(void *arg) {
  (void)arg;
  for (;;) {
    int any = 0;
    const TickType_t next = crazysim_fw_timers_next(&any);
    if (any && (int32_t)(next - tick_count) <= 0) {
      crazysim_fw_timers_run(tick_count);
      continue;
    }
    crazysim_fw_sched_block(&timer_service_object, any ? next - tick_count : portMAX_DELAY);
  }
}

void crazysim_fw_timers_changed(void) { wake_task(timer_task, &timer_service_object); }

TaskHandle_t xTimerGetTimerDaemonTaskHandle(void) { return timer_task; }

/* The firmware's main() calls this after creating the system task; here the host's boot
 * calls it (crazysim_fw_boot): it creates the timer service and returns, and the host then
 * runs the scheduler tick by tick. There is no idle task: the host calls the idle hook
 * once per tick after every task has blocked. */
void vTaskStartScheduler(void) {
  if (scheduler_started) return;
  scheduler_started = 1;
  timer_task = task_new(timer_service, "Tmr Svc", configTIMER_TASK_STACK_DEPTH, NULL,
                        configTIMER_TASK_PRIORITY);
}

void vTaskEndScheduler(void) { crazysim_fw_stop("scheduler_ended", "vTaskEndScheduler called"); }
