#include "runtime/world/crash_cause.h"

namespace crazysim::rt {

const char* crash_cause_name(CrashCause c) {
  switch (c) {
    case CrashCause::None:
      return "none";
    case CrashCause::Impact:
      return "impact";
    case CrashCause::Collision:
      return "collision";
    case CrashCause::Obstacle:
      return "obstacle";
    case CrashCause::Killed:
      return "killed";
    case CrashCause::BrownOut:
      return "brown_out";
    case CrashCause::Numerical:
      return "numerical";
    case CrashCause::Tumbled:
      return "tumbled";
  }
  return "?";
}

}  // namespace crazysim::rt
