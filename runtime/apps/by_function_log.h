// A LOG_ADD_BY_FUNCTION variable of C firmware code (an app's, or a checkout's own):
// log.h's logByFunction_t holds one acquire function (chosen by the variable's type) and
// its data pointer. The drone's registry points at `value`, which acquire() refreshes
// after a tick; both runtime/apps and runtime/fwloop serve such variables this way.
#pragma once

#include <cstdint>

#include "firmware/registry.h"

namespace crazysim::rt::apps {

// log.h's logByFunction_t, as laid out for the host.
struct LogByFunctionC {
  void (*acquire)(void);  // the union of typed functions: call it through its real type
  void* data;
};

struct ByFunctionLog {
  fw::VarType type;
  void (*function)(void) = nullptr;  // null: nothing to call, `value` stays 0
  void* data = nullptr;
  union {
    std::uint8_t u8;
    std::uint16_t u16;
    std::uint32_t u32;
    std::int8_t i8;
    std::int16_t i16;
    std::int32_t i32;
    float f;
  } value{};

  // Calls the function with the firmware's tick (the caller holds the fault guard).
  void acquire(std::uint32_t now);
};

}  // namespace crazysim::rt::apps
