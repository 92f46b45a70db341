/* Compiled into every app by `crazysim app build`: tells the loader where the app's
 * PARAM_GROUP and LOG_GROUP tables are (the linker gathers them into one section each and
 * marks its bounds) and which SDK interface the app was built against. */
#include <stddef.h>

#include "log.h"
#include "param.h"

extern struct param_s __start_crazysim_param[] __attribute__((weak, visibility("hidden")));
extern struct param_s __stop_crazysim_param[] __attribute__((weak, visibility("hidden")));
extern const struct log_s __start_crazysim_log[] __attribute__((weak, visibility("hidden")));
extern const struct log_s __stop_crazysim_log[] __attribute__((weak, visibility("hidden")));

const int crazysim_app_abi_version = CRAZYSIM_SDK_ABI_VERSION;

struct param_s *crazysim_app_params(size_t *count) {
  *count = __start_crazysim_param ? (size_t)(__stop_crazysim_param - __start_crazysim_param) : 0;
  return __start_crazysim_param;
}

const struct log_s *crazysim_app_logs(size_t *count) {
  *count = __start_crazysim_log ? (size_t)(__stop_crazysim_log - __start_crazysim_log) : 0;
  return __start_crazysim_log;
}

/* An app runs inside crazysim's process: its calls to the C library's ways out of a program
 * (exit, _exit, _Exit, quick_exit, abort) must end the app, not the simulation or the whole
 * suite. The app's shared object is linked with these definitions (hidden, so its own calls
 * bind to them whatever the language or the call site: a C task, a C++ std::exit); each
 * hands the call to the host, which stops that drone's app as the firmware would stop, with
 * an event naming the drone, the app and the call. The same for a failed allocation: the
 * real firmware's malloc-failed hook stops the motors and halts. */
void crazysim_app_stop(const char *call, unsigned long long value) __attribute__((noreturn));
void *crazysim_app_malloc(size_t size);
void *crazysim_app_calloc(size_t count, size_t size);
void *crazysim_app_realloc(void *ptr, size_t size);

#define CRAZYSIM_APP_LOCAL __attribute__((visibility("hidden")))

CRAZYSIM_APP_LOCAL __attribute__((noreturn)) void exit(int status) {
  crazysim_app_stop("exit", (unsigned long long)(unsigned)status);
}
CRAZYSIM_APP_LOCAL __attribute__((noreturn)) void _exit(int status) {
  crazysim_app_stop("_exit", (unsigned long long)(unsigned)status);
}
CRAZYSIM_APP_LOCAL __attribute__((noreturn)) void _Exit(int status) {
  crazysim_app_stop("_Exit", (unsigned long long)(unsigned)status);
}
CRAZYSIM_APP_LOCAL __attribute__((noreturn)) void quick_exit(int status) {
  crazysim_app_stop("quick_exit", (unsigned long long)(unsigned)status);
}
CRAZYSIM_APP_LOCAL __attribute__((noreturn)) void abort(void) { crazysim_app_stop("abort", 0); }

CRAZYSIM_APP_LOCAL void *malloc(size_t size) { return crazysim_app_malloc(size); }
CRAZYSIM_APP_LOCAL void *calloc(size_t count, size_t size) {
  return crazysim_app_calloc(count, size);
}
CRAZYSIM_APP_LOCAL void *realloc(void *ptr, size_t size) { return crazysim_app_realloc(ptr, size); }
