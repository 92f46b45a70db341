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
