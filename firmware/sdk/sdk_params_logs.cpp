// param_logic.h and log.h: the drone's params and logs by group and name. A varid is the
// variable's TOC id (its place in the drone's table, firmware/registry.h).
#include <cstring>
#include <string>

#include "firmware/param_store.h"
#include "firmware/registry.h"
#include "firmware/sdk/app_context.h"
#include "firmware/stack.h"
#include "log.h"
#include "param.h"

using crazysim::fw::Registry;
using crazysim::fw::VarType;
using crazysim::fw::sdk::current;

namespace {

constexpr std::uint16_t kInvalid = 0xffffu;

Registry* registry() {
  auto* c = current();
  return c && c->stack ? &c->stack->registry : nullptr;
}

int param_index(paramVarId_t id) {
  Registry* r = registry();
  if (r == nullptr || id.id == kInvalid || id.id >= r->params().size()) return -1;
  return id.id;
}

int log_index(logVarId_t id) {
  Registry* r = registry();
  if (r == nullptr || id == kInvalid || id >= r->logs().size()) return -1;
  return id;
}

// A log value as a read by the app sees it: the values computed when read brought up to
// date first (log.c's by-function variables).
double log_read(int index) {
  current()->stack->refresh_logs();
  return registry()->log_value(index);
}

paramVarId_t param_id(int index) {
  paramVarId_t id;
  id.id = index < 0 ? kInvalid : static_cast<std::uint16_t>(index);
  id.index = id.id;
  return id;
}

bool is_float(VarType t) { return t == VarType::Float; }

}  // namespace

extern "C" {

paramVarId_t paramGetVarId(const char* group, const char* name) {
  Registry* r = registry();
  if (r == nullptr || group == nullptr || name == nullptr) return param_id(-1);
  return param_id(r->find_param(std::string(group) + "." + name));
}

paramVarId_t paramGetVarIdFromComplete(const char* complete_name) {
  Registry* r = registry();
  if (r == nullptr || complete_name == nullptr) return param_id(-1);
  return param_id(r->find_param(complete_name));
}

int paramGetType(paramVarId_t varid) {
  const int i = param_index(varid);
  if (i < 0) return 0;
  return crazysim::fw::param_toc_type(registry()->params()[static_cast<std::size_t>(i)]);
}

void paramGetGroupAndName(paramVarId_t varid, char** group, char** name) {
  const int i = param_index(varid);
  if (i < 0) {
    if (group) *group = nullptr;
    if (name) *name = nullptr;
    return;
  }
  const auto& e = registry()->params()[static_cast<std::size_t>(i)];
  if (group) *group = const_cast<char*>(e.group.c_str());
  if (name) *name = const_cast<char*>(e.name.c_str());
}

uint8_t paramVarSize(int type) { return static_cast<uint8_t>(1u << (type & PARAM_BYTES_MASK)); }

float paramGetFloat(paramVarId_t varid) {
  const int i = param_index(varid);
  return i < 0 ? 0.0f : static_cast<float>(registry()->param_value(i));
}

int paramGetInt(paramVarId_t varid) {
  const int i = param_index(varid);
  if (i < 0) return 0;
  const auto& e = registry()->params()[static_cast<std::size_t>(i)];
  const double v = registry()->param_value(i);
  if (is_float(e.type)) return static_cast<int>(static_cast<float>(v));
  return e.type == VarType::Uint32 ? static_cast<int>(static_cast<unsigned int>(v))
                                   : static_cast<int>(v);
}

unsigned int paramGetUint(paramVarId_t varid) {
  return static_cast<unsigned int>(paramGetInt(varid));
}

void paramSetInt(paramVarId_t varid, int valuei) {
  const int i = param_index(varid);
  if (i < 0) return;
  const auto& e = registry()->params()[static_cast<std::size_t>(i)];
  // As the firmware: the int is stored into the variable's own type (wrapping, not
  // saturating, for the integer types).
  switch (e.type) {
    case VarType::Uint8:
      registry()->set_param_value(i, static_cast<std::uint8_t>(valuei));
      break;
    case VarType::Int8:
      registry()->set_param_value(i, static_cast<std::int8_t>(valuei));
      break;
    case VarType::Uint16:
      registry()->set_param_value(i, static_cast<std::uint16_t>(valuei));
      break;
    case VarType::Int16:
      registry()->set_param_value(i, static_cast<std::int16_t>(valuei));
      break;
    case VarType::Uint32:
      registry()->set_param_value(i, static_cast<std::uint32_t>(valuei));
      break;
    case VarType::Int32:
      registry()->set_param_value(i, valuei);
      break;
    case VarType::Float:
      registry()->set_param_value(i, static_cast<float>(valuei));
      break;
  }
}

void paramSetFloat(paramVarId_t varid, float valuef) {
  const int i = param_index(varid);
  if (i < 0) return;
  registry()->set_param_value(i, valuef);
}

bool paramPersistentStoreByVarId(paramVarId_t varid) {
  const int i = param_index(varid);
  auto* c = current();
  if (i < 0 || c == nullptr || c->stack == nullptr) return false;
  return c->stack->param_service.store_persistent(i);
}

logVarId_t logGetVarId(const char* group, const char* name) {
  Registry* r = registry();
  if (r == nullptr || group == nullptr || name == nullptr) return kInvalid;
  const int i = r->find_log(std::string(group) + "." + name);
  return i < 0 ? kInvalid : static_cast<logVarId_t>(i);
}

int logGetType(logVarId_t varid) {
  const int i = log_index(varid);
  if (i < 0) return 0;
  return crazysim::fw::log_type_code(registry()->logs()[static_cast<std::size_t>(i)].type);
}

void logGetGroupAndName(logVarId_t varid, char** group, char** name) {
  const int i = log_index(varid);
  if (i < 0) {
    if (group) *group = nullptr;
    if (name) *name = nullptr;
    return;
  }
  const auto& e = registry()->logs()[static_cast<std::size_t>(i)];
  if (group) *group = const_cast<char*>(e.group.c_str());
  if (name) *name = const_cast<char*>(e.name.c_str());
}

void* logGetAddress(logVarId_t varid) {
  const int i = log_index(varid);
  if (i < 0) return nullptr;
  return const_cast<void*>(registry()->logs()[static_cast<std::size_t>(i)].ptr);
}

uint8_t logVarSize(int type) {
  switch (type & 0x0F) {
    case LOG_UINT8:
    case LOG_INT8:
      return 1;
    case LOG_UINT16:
    case LOG_INT16:
    case LOG_FP16:
      return 2;
    case LOG_UINT32:
    case LOG_INT32:
    case LOG_FLOAT:
      return 4;
    default:
      return 0;
  }
}

float logGetFloat(logVarId_t varid) {
  const int i = log_index(varid);
  return i < 0 ? 0.0f : static_cast<float>(log_read(i));
}

int logGetInt(logVarId_t varid) {
  const int i = log_index(varid);
  if (i < 0) return 0;
  const auto& e = registry()->logs()[static_cast<std::size_t>(i)];
  const double v = log_read(i);
  if (is_float(e.type)) return static_cast<int>(static_cast<float>(v));
  return e.type == VarType::Uint32 ? static_cast<int>(static_cast<unsigned int>(v))
                                   : static_cast<int>(v);
}

unsigned int logGetUint(logVarId_t varid) { return static_cast<unsigned int>(logGetInt(varid)); }

}  // extern "C"
