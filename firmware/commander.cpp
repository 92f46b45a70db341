#include "firmware/commander.h"

#include <algorithm>

namespace crazysim::fw {

bool Commander::set_setpoint(const setpoint_t& setpoint, int priority, std::uint32_t now_ms) {
  if (priority < priority_) return false;
  setpoint_ = setpoint;
  setpoint_.timestamp = now_ms;
  priority_ = priority;
  return true;
}

void Commander::notify_setpoints_stop(std::uint32_t remain_valid_ms, std::uint32_t now_ms) {
  const std::uint32_t remain = std::min(remain_valid_ms, kCommanderWdtTimeoutShutdownMs);
  const std::uint32_t setback = std::min(kCommanderWdtTimeoutShutdownMs - remain, now_ms);
  setpoint_.timestamp = now_ms - setback;
  priority_ = kCommanderPriorityHighLevel;
}

void Commander::get_setpoint(setpoint_t* out, const state_t& /*state*/) const { *out = setpoint_; }

}  // namespace crazysim::fw
