// The commander (commander.c): the active setpoint by priority, timestamped when taken.
#pragma once

#include <cstdint>

#include "firmware/stabilizer_types.h"

namespace crazysim::fw {

enum CommanderPriority : int {
  kCommanderPriorityDisable = 0,
  kCommanderPriorityHighLevel = 1,  // lowest of the real sources
  kCommanderPriorityCrtp = 2,
  kCommanderPriorityExtRx = 3,
};

constexpr std::uint32_t kCommanderWdtTimeoutStabilizeMs = 500;
constexpr std::uint32_t kCommanderWdtTimeoutShutdownMs = 2000;

class Commander {
 public:
  // Takes `setpoint` if `priority` >= the active one; stamps it with `now_ms`.
  // Returns whether it was taken.
  bool set_setpoint(const setpoint_t& setpoint, int priority, std::uint32_t now_ms);
  // notifySetpointsStop: relax to the high-level priority; the current setpoint stays
  // valid for `remain_valid_ms` more before the watchdog counts it as stale.
  void notify_setpoints_stop(std::uint32_t remain_valid_ms, std::uint32_t now_ms);
  // The active setpoint; remembers the state for the high-level commander.
  void get_setpoint(setpoint_t* out, const state_t& state) const;
  int active_priority() const { return priority_; }
  // commanderRelaxPriority: the lowest source (the high-level commander) may take over.
  void relax_priority() { priority_ = kCommanderPriorityHighLevel; }
  // Time since the active setpoint was stamped (ms).
  std::uint32_t inactivity_ms(std::uint32_t now_ms) const { return now_ms - setpoint_.timestamp; }
  const setpoint_t& current() const { return setpoint_; }

 private:
  setpoint_t setpoint_{};
  int priority_ = kCommanderPriorityDisable;
};

}  // namespace crazysim::fw
