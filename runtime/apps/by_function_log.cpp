#include "runtime/apps/by_function_log.h"

namespace crazysim::rt::apps {

namespace {
template <class T>
T call_as(void (*fn)(void), std::uint32_t now, void* data) {
  return reinterpret_cast<T (*)(std::uint32_t, void*)>(fn)(now, data);
}
}  // namespace

void ByFunctionLog::acquire(std::uint32_t now) {
  if (function == nullptr) return;
  switch (type) {
    case fw::VarType::Uint8:
      value.u8 = call_as<std::uint8_t>(function, now, data);
      break;
    case fw::VarType::Uint16:
      value.u16 = call_as<std::uint16_t>(function, now, data);
      break;
    case fw::VarType::Uint32:
      value.u32 = call_as<std::uint32_t>(function, now, data);
      break;
    case fw::VarType::Int8:
      value.i8 = call_as<std::int8_t>(function, now, data);
      break;
    case fw::VarType::Int16:
      value.i16 = call_as<std::int16_t>(function, now, data);
      break;
    case fw::VarType::Int32:
      value.i32 = call_as<std::int32_t>(function, now, data);
      break;
    case fw::VarType::Float:
      value.f = call_as<float>(function, now, data);
      break;
  }
}

}  // namespace crazysim::rt::apps
