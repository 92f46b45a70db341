#include "runtime/sim/run_result.h"

namespace crazysim::rt {

std::string run_label(const RunResult& r) {
  return r.variant.empty() ? r.file : r.file + " [" + r.variant + "]";
}

}  // namespace crazysim::rt
