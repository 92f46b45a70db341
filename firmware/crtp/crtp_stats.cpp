#include "firmware/crtp/crtp_stats.h"

#include "firmware/registry.h"

namespace crazysim::fw {

void CrtpStats::register_logs(Registry& r) {
  r.add_log("crtp", "rxRate", VarType::Uint16, &rxRate)
      .describe("1/s", "CRTP packets received from the link per second (over 500 ms)");
  r.add_log("crtp", "txRate", VarType::Uint16, &txRate)
      .describe("1/s", "CRTP packets sent to the link per second (over 500 ms)");
}

}  // namespace crazysim::fw
