#include "firmware/pm.h"

#include "firmware/registry.h"

namespace crazysim::fw {

void PowerManagement::register_params(Registry& r) {
  r.log_float("pm", "vbat", &vbat);
  r.add_log("pm", "state", VarType::Int8, &state);
}

}  // namespace crazysim::fw
