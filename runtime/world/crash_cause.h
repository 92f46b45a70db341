// Why a drone crashed: what the world reports (impact, collision, obstacle, killed,
// brown_out, numerical) and what the flight state adds (tumbled). runtime/sim/drone_state.h.
#pragma once

namespace crazysim::rt {

enum class CrashCause { None, Impact, Collision, Obstacle, Killed, BrownOut, Numerical, Tumbled };
const char* crash_cause_name(CrashCause c);  // "impact", "collision", ..., "tumbled"

}  // namespace crazysim::rt
